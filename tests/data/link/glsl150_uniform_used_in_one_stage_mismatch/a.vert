#version 150
uniform vec4 u;
void main() { gl_Position = vec4(0.0); }
