#version 300 es
uniform U { vec4 a; };
void main() { gl_Position = a; }
