#version 450
layout(set = 0, binding = 0) uniform Material { vec4 tint; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
    color = tint * vec4(uv, 0.0, 1.0);
}
