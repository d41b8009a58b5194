#version 430
uniform U { vec4 a; };
out vec4 o;
void main() { o = a; }
