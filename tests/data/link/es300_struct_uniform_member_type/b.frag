#version 300 es
precision mediump float;
out vec4 o;
struct S { vec3 a; };
uniform S u;
void main() { o = vec4(u.a, 1.0); }
