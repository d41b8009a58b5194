#version 300 es
precision mediump float;
out vec4 o;
uniform U { vec3 a; };
void main() { o = vec4(a, 1.0); }
