#version 100
uniform highp vec4 u;
void main() { gl_Position = u; }
