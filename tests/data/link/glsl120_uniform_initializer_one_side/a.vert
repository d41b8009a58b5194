#version 120
uniform float u = 1.0;
void main() { gl_Position = vec4(u); }
