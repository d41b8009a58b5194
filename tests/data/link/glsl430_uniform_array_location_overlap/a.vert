#version 430
layout(location = 0) uniform vec4 a[3];
void main() { gl_Position = a[0] + a[1] + a[2]; }
