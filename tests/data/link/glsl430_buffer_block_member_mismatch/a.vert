#version 430
buffer B { vec4 a; };
void main() { gl_Position = a; }
