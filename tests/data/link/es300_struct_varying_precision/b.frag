#version 300 es
precision mediump float;
out vec4 o;
struct S { mediump vec4 a; };
in S v;
void main() { o = v.a; }
