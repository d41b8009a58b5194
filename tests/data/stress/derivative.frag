#version 330
in vec2 uv;
out float result;
void main() {
    result = fwidth(uv.x);
}
