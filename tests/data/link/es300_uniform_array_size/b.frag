#version 300 es
precision mediump float;
out vec4 o;
uniform highp vec4 u[3];
void main() { o = u[0]; }
