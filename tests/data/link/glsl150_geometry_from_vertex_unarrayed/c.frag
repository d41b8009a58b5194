#version 150
in float gc;
out vec4 o;
void main() { o = vec4(gc); }
