#version 300 es
uniform U { vec4 a; vec4 b; } u;
void main() { gl_Position = u.a; }
