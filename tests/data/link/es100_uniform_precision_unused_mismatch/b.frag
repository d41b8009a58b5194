#version 100
precision mediump float;
uniform mediump vec4 u;
void main() { gl_FragColor = vec4(1.0); }
