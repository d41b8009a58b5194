#version 330 core
// glint: valid
//
// Environment mapping with a cube map, vertex half. The reflection is
// computed in world space, because the cube map is aligned with the world,
// not with the camera.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 viewProjection;
uniform mat3 normalToWorld; // inverse transpose of model's upper 3x3

out vec3 vWorldPosition;
out vec3 vWorldNormal;

void main()
{
    vec4 world4 = model * vec4(position, 1.0);
    vWorldPosition = world4.xyz / world4.w;
    // Normalised later, per fragment: interpolation shortens it anyway.
    vWorldNormal = normalToWorld * normal;
    gl_Position = viewProjection * world4;
}
