#version 310 es
uniform U { highp vec4 a; };
void main() { gl_Position = a; }
