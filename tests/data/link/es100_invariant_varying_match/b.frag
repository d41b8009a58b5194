#version 100
precision mediump float;
invariant varying vec4 v;
void main() { gl_FragColor = v; }
