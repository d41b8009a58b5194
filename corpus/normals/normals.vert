#version 150 core
// glint: valid
//
// Flat face normals, vertex stage. The mesh carries no normals at all: the
// geometry shader computes one per triangle. So this stage only transforms
// positions and forwards the eye-space position the normal is built from.

in vec3 position;
in vec4 colour;

uniform mat4 modelView;
uniform mat4 projection;

out vec3 vEyePosition;
out vec4 vColour;

void main()
{
    vec4 eye4 = modelView * vec4(position, 1.0);
    vEyePosition = eye4.xyz / eye4.w;
    vColour = colour;
    gl_Position = projection * eye4;
}
