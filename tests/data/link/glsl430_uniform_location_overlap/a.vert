#version 430
layout(location = 0) uniform vec4 a;
void main() { gl_Position = a; }
