#version 330
// The texel as looked up: the driver's unorm8 conversion against k / 255.
uniform sampler2D albedo;
uniform samplerCube sky;
in vec2 uv;
in vec3 direction;
out vec4 color;
void main() {
    color = vec4(texture(albedo, uv).rg, texture(sky, direction).ba);
}
