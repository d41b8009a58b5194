#version 100
struct S { mediump float a; };
uniform S u;
void main() { gl_Position = vec4(u.a); }
