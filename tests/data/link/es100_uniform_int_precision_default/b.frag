#version 100
precision mediump float;
uniform int n;
void main() { gl_FragColor = vec4(float(n)); }
