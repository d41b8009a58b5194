#version 300 es
in vec3 y;
void main() { gl_Position = vec4(y, 1.0); }
