#version 150
out float c;
void main() { c = 1.0; gl_Position = vec4(0.0); }
