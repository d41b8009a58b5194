#version 100
uniform highp float u;
void main() { gl_Position = vec4(u); }
