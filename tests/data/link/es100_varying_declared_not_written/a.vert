#version 100
varying vec4 v;
void main() { gl_Position = vec4(0.0); }
