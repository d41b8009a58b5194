#version 100
uniform mediump float u;
void main() { gl_Position = vec4(u); }
