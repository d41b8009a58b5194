#version 300 es
precision mediump float;
out vec4 o;
uniform int u;
void main() { o = vec4(float(u)); }
