#version 150
uniform U { vec4 a; };
void main() { gl_Position = a; }
