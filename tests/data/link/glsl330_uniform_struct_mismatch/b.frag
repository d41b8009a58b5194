#version 330
struct S { vec4 a; float b; };
uniform S u;
out vec4 o;
void main() { o = u.a * u.b; }
