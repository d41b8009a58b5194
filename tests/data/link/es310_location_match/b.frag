#version 310 es
precision mediump float;
out vec4 o;
layout(location = 1) in vec4 q;
void main() { o = q; }
