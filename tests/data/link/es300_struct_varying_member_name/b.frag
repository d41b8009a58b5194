#version 300 es
precision mediump float;
out vec4 o;
struct S { vec4 b; };
in S v;
void main() { o = v.b; }
