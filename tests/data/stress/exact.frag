#version 330
// glint: range(a, 1.0, 2.0)
// glint: range(b, 0.25, 0.5)
uniform float a;
uniform float b;
out vec2 result;
void main() {
    // One exact operation, then one rounded one.
    result = vec2(a * 0.5, a + b);
}
