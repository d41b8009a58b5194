#version 100
precision mediump float;
struct S { float b; };
uniform S u;
void main() { gl_FragColor = vec4(u.b); }
