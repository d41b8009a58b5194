#version 330 core
// Fragment inputs that are an interface block (with a flat integer member)
// and an array: the generated vertex shader declares the same block and
// array as outputs and writes each leaf.
in Surface {
    vec3 normal;
    flat int layer;
    vec2 uv;
} surface;
in float weights[2];
out vec4 colour;
void main() {
    float w = weights[0] * 0.25 + weights[1] * 0.75;
    colour = vec4(surface.normal * w, surface.uv.x * float(surface.layer));
}
