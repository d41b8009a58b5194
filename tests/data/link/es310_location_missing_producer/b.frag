#version 310 es
precision mediump float;
out vec4 o;
layout(location = 2) in vec4 p;
void main() { o = p; }
