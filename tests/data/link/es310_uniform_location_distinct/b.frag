#version 310 es
precision mediump float;
layout(location = 2) uniform highp vec4 b;
out vec4 o;
void main() { o = b; }
