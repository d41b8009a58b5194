#version 100
uniform int n;
void main() { gl_Position = vec4(float(n)); }
