#version 100
uniform sampler2D s;
void main() { gl_Position = texture2D(s, vec2(0.0)); }
