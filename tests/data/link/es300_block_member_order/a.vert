#version 300 es
uniform U { vec4 a; vec4 b; };
void main() { gl_Position = a + b; }
