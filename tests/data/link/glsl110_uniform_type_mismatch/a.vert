#version 110
uniform vec4 u;
void main() { gl_Position = u; }
