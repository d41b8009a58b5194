#version 330
struct Light { vec3 position; float power; };
uniform Light light;
in vec3 p;
out float result;
void main() {
    result = light.power / length(light.position - p);
}
