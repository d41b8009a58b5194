#version 300 es
precision mediump float;
out vec4 o;
uniform U { highp vec4 a; } u[3];
void main() { o = u[0].a; }
