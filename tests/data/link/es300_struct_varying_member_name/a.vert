#version 300 es
struct S { vec4 a; };
out S v;
void main() { v.a = vec4(1.0); gl_Position = vec4(0.0); }
