#version 300 es
uniform U { highp vec4 a; } u;
void main() { gl_Position = u.a; }
