#version 310 es
layout(binding = 1) uniform highp sampler2D s;
void main() { gl_Position = texture(s, vec2(0.0)); }
