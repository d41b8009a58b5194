#version 300 es
precision mediump float;
out vec4 o;
uniform U { highp vec4 a; } y;
void main() { o = y.a; }
