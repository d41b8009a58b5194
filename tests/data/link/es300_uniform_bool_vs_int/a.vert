#version 300 es
uniform bool u;
void main() { gl_Position = vec4(u ? 1.0 : 0.0); }
