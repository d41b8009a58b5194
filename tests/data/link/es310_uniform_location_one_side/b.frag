#version 310 es
precision mediump float;
out vec4 o;
uniform highp vec4 u;
void main() { o = u; }
