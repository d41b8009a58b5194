#version 330
// glint: range(vNormal, 0.0, 0.0)
in vec3 vNormal;
out vec3 normal;
void main() {
    normal = normalize(vNormal);
}
