#version 310 es
layout(std140, binding = 1) uniform U { vec4 a; };
void main() { gl_Position = a; }
