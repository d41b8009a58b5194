#version 150
in vec4 v;
out vec4 o;
void main() { o = vec4(1.0); }
