#version 320 es
out vec4 c;
void main() { c = vec4(1.0); gl_Position = vec4(0.0); }
