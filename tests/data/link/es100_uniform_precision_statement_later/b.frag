#version 100
precision highp float;
uniform mediump float u;
precision lowp float;
void main() { gl_FragColor = vec4(u); }
