#version 430
layout(location = 2) uniform vec4 u;
out vec4 o;
void main() { o = u; }
