#version 300 es
uniform U { vec4 a; } u[2];
void main() { gl_Position = u[0].a; }
