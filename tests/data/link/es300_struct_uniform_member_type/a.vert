#version 300 es
struct S { vec4 a; };
uniform S u;
void main() { gl_Position = u.a; }
