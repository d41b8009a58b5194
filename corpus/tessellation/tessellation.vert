#version 400 core
// glint: valid
//
// Tessellation pipeline, vertex stage. With tessellation the vertex shader
// runs on the coarse control points only, so it does no projection: the
// evaluation shader projects the generated vertices.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;

out vec3 vPosition;
out vec3 vNormal;
out vec4 vColour;

void main()
{
    vPosition = position;
    vNormal = normal;
    vColour = colour;
    // gl_Position is not read by the next stages; vPosition carries it.
    gl_Position = vec4(position, 1.0);
}
