#version 330 core
layout(std140) uniform U { vec4 a; };
void main() { gl_Position = a; }
