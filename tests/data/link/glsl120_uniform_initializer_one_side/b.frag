#version 120
uniform float u;
void main() { gl_FragColor = vec4(u); }
