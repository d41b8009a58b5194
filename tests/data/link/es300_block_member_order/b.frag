#version 300 es
precision mediump float;
out vec4 o;
uniform U { vec4 b; vec4 a; };
void main() { o = a + b; }
