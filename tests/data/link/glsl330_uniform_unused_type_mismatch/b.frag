#version 330
uniform vec3 u;
out vec4 o;
void main() { o = vec4(1.0); }
