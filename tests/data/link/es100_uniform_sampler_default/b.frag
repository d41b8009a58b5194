#version 100
precision mediump float;
uniform sampler2D s;
void main() { gl_FragColor = texture2D(s, vec2(0.0)); }
