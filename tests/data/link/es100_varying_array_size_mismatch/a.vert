#version 100
varying vec4 v[2];
void main() { v[0] = vec4(1.0); v[1] = vec4(0.0); gl_Position = vec4(0.0); }
