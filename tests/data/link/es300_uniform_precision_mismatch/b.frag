#version 300 es
precision mediump float;
out vec4 o;
uniform mediump vec4 u;
void main() { o = u; }
