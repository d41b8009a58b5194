#version 300 es
uniform vec4 u[2];
void main() { gl_Position = u[0] + u[1]; }
