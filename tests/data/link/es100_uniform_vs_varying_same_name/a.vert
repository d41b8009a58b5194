#version 100
uniform vec4 v;
void main() { gl_Position = v; }
