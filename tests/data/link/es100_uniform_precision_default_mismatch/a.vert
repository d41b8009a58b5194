#version 100
uniform float u;
void main() { gl_Position = vec4(u); }
