#version 430
layout(location = 0) uniform vec4 b;
out vec4 o;
void main() { o = b; }
