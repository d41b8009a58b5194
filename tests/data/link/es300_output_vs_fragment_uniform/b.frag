#version 300 es
precision mediump float;
out vec4 o;
uniform vec4 y;
void main() { o = y; }
