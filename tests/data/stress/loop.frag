#version 330
// glint: range(c, -2.0, 0.5)
uniform float c;
out float escape;
float step(float z) {
    return z * z + c;
}
void main() {
    float z = 0.0;
    float n = 0.0;
    for (int i = 0; i < 64; i++) {
        z = step(z);
        if (abs(z) > 2.0) {
            break;
        }
        n += 1.0;
    }
    escape = n;
}
