#version 300 es
uniform vec4 u;
void main() { gl_Position = u; }
