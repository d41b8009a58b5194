#version 330
uniform sampler2D albedo;
in vec2 uv;
out vec4 color;
void main() {
    vec4 texel = texture(albedo, uv);
    color = texel * 2.0 - 1.0;
}
