#version 100
struct A { float x; };
struct B { A a; };
uniform B u;
void main() { gl_Position = vec4(u.a.x); }
