#version 100
precision mediump float;
uniform mediump float u;
void main() { gl_FragColor = vec4(u); }
