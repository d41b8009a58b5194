#version 150
uniform vec3 u;
out vec4 o;
void main() { o = vec4(u, 1.0); }
