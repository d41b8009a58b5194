#version 100
varying vec4 v;
varying vec2 w;
void main() { v = vec4(1.0); w = vec2(0.0); gl_Position = vec4(0.0); }
