#version 310 es
layout(location = 1) out vec4 p;
void main() { p = vec4(1.0); gl_Position = vec4(0.0); }
