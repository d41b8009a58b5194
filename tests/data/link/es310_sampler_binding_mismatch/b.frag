#version 310 es
precision mediump float;
out vec4 o;
layout(binding = 2) uniform highp sampler2D s;
void main() { o = texture(s, vec2(0.0)); }
