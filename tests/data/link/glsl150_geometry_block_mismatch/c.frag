#version 150
in vec4 gc;
out vec4 o;
void main() { o = gc; }
