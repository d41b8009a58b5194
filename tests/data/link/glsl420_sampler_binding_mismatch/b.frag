#version 420
layout(binding = 2) uniform sampler2D s;
out vec4 o;
void main() { o = texture(s, vec2(0.0)); }
