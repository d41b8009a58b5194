#version 310 es
precision mediump float;
out vec4 o;
layout(std140, binding = 2) uniform U { highp vec4 a; };
void main() { o = a; }
