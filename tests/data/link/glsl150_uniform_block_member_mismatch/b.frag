#version 150
uniform U { vec4 a; float b; };
out vec4 o;
void main() { o = a * b; }
