#version 330
struct S { vec4 a; };
uniform S u;
void main() { gl_Position = u.a; }
