#version 310 es
precision mediump float;
out vec4 o;
layout(location = 1) in vec3 q;
void main() { o = vec4(q, 1.0); }
