#version 300 es
uniform U { vec4 a; } x;
void main() { gl_Position = x.a; }
