#version 300 es
uniform highp vec4 u;
void main() { gl_Position = u; }
