#version 100
precision mediump float;
uniform bool b;
void main() { gl_FragColor = vec4(b ? 1.0 : 0.0); }
