#version 300 es
uniform U { vec4 a; } u;
void main() { gl_Position = u.a; }
