#version 420
uniform sampler2D s;
out vec4 o;
void main() { o = texture(s, vec2(0.0)); }
