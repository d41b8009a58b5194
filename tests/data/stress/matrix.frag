#version 330
uniform mat3 m;
in vec3 v;
out vec3 result;
void main() {
    result = m * v;
}
