#version 150
uniform U { vec4 a; } y;
out vec4 o;
void main() { o = y.a; }
