#version 100
precision mediump float;
uniform vec3 u;
void main() { gl_FragColor = vec4(u, 1.0); }
