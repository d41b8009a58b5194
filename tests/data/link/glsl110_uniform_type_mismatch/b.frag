#version 110
uniform vec3 u;
void main() { gl_FragColor = vec4(u, 1.0); }
