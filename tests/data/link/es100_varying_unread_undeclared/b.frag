#version 100
precision mediump float;
varying vec4 v;
void main() { gl_FragColor = vec4(1.0); }
