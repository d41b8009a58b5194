#version 310 es
layout(location = 0) uniform vec4 a[2];
void main() { gl_Position = a[0] + a[1]; }
