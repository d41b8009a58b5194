#version 330
struct S { vec4 b; };
in S v;
out vec4 o;
void main() { o = v.b; }
