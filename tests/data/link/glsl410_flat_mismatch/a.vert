#version 410
out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
