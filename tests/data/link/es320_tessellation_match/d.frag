#version 320 es
precision mediump float;
out vec4 o;
in vec4 e;
void main() { o = e; }
