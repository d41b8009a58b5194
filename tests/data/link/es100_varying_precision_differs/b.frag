#version 100
precision mediump float;
varying lowp vec4 v;
void main() { gl_FragColor = v; }
