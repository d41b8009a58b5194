#version 100
precision mediump float;
struct A { float x; };
struct B { A a; };
uniform B u;
void main() { gl_FragColor = vec4(u.a.x); }
