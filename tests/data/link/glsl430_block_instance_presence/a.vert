#version 430
uniform U { vec4 a; } x;
void main() { gl_Position = x.a; }
