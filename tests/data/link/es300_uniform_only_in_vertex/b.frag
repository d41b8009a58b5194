#version 300 es
precision mediump float;
out vec4 o;
uniform vec4 tint;
void main() { o = tint; }
