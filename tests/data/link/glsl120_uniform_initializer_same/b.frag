#version 120
uniform vec2 u = vec2(1.0, 2.0);
void main() { gl_FragColor = vec4(u, 0.0, 1.0); }
