#version 300 es
precision mediump float;
out vec4 o;
uniform mediump ivec4 u;
void main() { o = vec4(u); }
