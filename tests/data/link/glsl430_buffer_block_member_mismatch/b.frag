#version 430
buffer B { vec4 a; vec4 b; };
out vec4 o;
void main() { o = a + b; }
