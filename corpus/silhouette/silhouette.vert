#version 150 core
// glint: valid
//
// Silhouette edges, vertex stage. It only transforms positions: the
// geometry shader needs eye-space positions to build face normals, and
// clip-space positions to emit the edge lines.

in vec3 position;

uniform mat4 modelView;
uniform mat4 projection;

out vec3 vEyePosition;

void main()
{
    vec4 eye4 = modelView * vec4(position, 1.0);
    vEyePosition = eye4.xyz / eye4.w;
    // Written here so that gl_in[].gl_Position is defined in the next stage.
    gl_Position = projection * eye4;
}
