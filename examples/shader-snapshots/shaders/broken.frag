#version 330 core
// Two errors: a missing `;` and a type mismatch.
out vec4 color;

void main()
{
    float k = 1.0
    color = vec3(k);
}
