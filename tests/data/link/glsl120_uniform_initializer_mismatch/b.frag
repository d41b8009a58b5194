#version 120
uniform float u = 2.0;
void main() { gl_FragColor = vec4(u); }
