#version 430
layout(location = 1) uniform vec4 u;
void main() { gl_Position = u; }
