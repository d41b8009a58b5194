#version 410
layout(location = 0) in vec4 q;
out vec4 o;
void main() { o = q; }
