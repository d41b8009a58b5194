#version 100
precision mediump float;
struct T { float a; };
uniform T u;
void main() { gl_FragColor = vec4(u.a); }
