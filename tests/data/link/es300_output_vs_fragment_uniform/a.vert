#version 300 es
out vec4 y;
void main() { y = vec4(0.0); gl_Position = vec4(0.0); }
