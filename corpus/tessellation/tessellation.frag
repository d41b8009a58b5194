#version 400 core
// glint: valid
//
// Tessellation pipeline, fragment stage: per-pixel diffuse lighting of the
// refined surface, so the added triangles show up as smooth shading.

uniform vec3 lightPosition; // eye space
uniform vec3 ambient;

in vec3 teEyePosition;
in vec3 teNormal;
in vec4 teColour;

layout(location = 0) out vec4 fragColour;

void main()
{
    vec3 normal = normalize(teNormal); // interpolation shortens it
    vec3 toLight = normalize(lightPosition - teEyePosition);
    float diffuse = max(dot(normal, toLight), 0.0);

    fragColour = vec4(teColour.rgb * (ambient + diffuse), teColour.a);
}
