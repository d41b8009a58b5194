#version 300 es
precision mediump float;
out vec4 o;
uniform U { vec4 c; } u;
void main() { o = u.c; }
