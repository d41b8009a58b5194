#version 330 core
layout(packed) uniform U { vec4 a; };
out vec4 o;
void main() { o = a; }
