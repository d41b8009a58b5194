#version 330
// glint: range(x, 10000000.0, 1000000000.0)
uniform float x;
out vec2 result;
void main() {
    result = vec2((x + 1.0) - x, sqrt(x + 1.0) - sqrt(x));
}
