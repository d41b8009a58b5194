#version 330 core
// glint: valid
//
// Per-pixel Phong in the core profile: the same algorithm as ../phong, with
// what 3.30 core removed replaced by user state. The built-in matrices
// become uniforms, the built-in attributes become `in` variables with
// explicit locations, and `varying` becomes `out`.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
layout(location = 3) in float materialShininess;
layout(location = 4) in vec3 materialSpecular;

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix; // inverse transpose of modelView's upper 3x3

out VertexData
{
    vec3 eyePosition;
    vec3 normal;
    vec4 colour;
    vec3 specular;
    float shininess;
} vertexOut;

void main()
{
    vec4 eye4 = modelView * vec4(position, 1.0);
    vertexOut.eyePosition = eye4.xyz / eye4.w;
    vertexOut.normal = normalMatrix * normal;
    vertexOut.colour = colour;
    vertexOut.specular = materialSpecular;
    vertexOut.shininess = materialShininess;

    gl_Position = projection * eye4;
}
