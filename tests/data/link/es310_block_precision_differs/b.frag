#version 310 es
precision mediump float;
out vec4 o;
uniform U { mediump vec4 a; };
void main() { o = a; }
