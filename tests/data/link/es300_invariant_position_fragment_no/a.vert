#version 300 es
invariant gl_Position;
void main() { gl_Position = vec4(0.0); }
