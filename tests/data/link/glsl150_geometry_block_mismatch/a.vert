#version 150
out V { vec4 c; } v;
void main() { v.c = vec4(1.0); gl_Position = vec4(0.0); }
