#version 420
layout(binding = 1) uniform sampler2D s;
void main() { gl_Position = texture(s, vec2(0.0)); }
