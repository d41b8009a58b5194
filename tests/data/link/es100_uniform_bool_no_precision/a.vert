#version 100
uniform bool b;
void main() { gl_Position = vec4(b ? 1.0 : 0.0); }
