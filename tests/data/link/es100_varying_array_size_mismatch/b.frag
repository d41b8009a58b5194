#version 100
precision mediump float;
varying vec4 v[3];
void main() { gl_FragColor = v[0]; }
