#version 100
precision mediump float;
struct S { mediump float a; };
uniform S u;
void main() { gl_FragColor = vec4(u.a); }
