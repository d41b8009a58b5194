#version 400 core
// glint: valid
//
// Tessellation evaluation: runs once per generated vertex. gl_TessCoord
// holds its barycentric weights in the triangle, which interpolate every
// per-vertex input.

layout(triangles, equal_spacing, ccw) in;

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;

in vec3 tcPosition[];
in vec3 tcNormal[];
in vec4 tcColour[];

out vec3 teEyePosition;
out vec3 teNormal;
out vec4 teColour;

void main()
{
    vec3 w = gl_TessCoord;
    vec3 position = w.x * tcPosition[0] + w.y * tcPosition[1] + w.z * tcPosition[2];
    vec3 normal = w.x * tcNormal[0] + w.y * tcNormal[1] + w.z * tcNormal[2];
    teColour = w.x * tcColour[0] + w.y * tcColour[1] + w.z * tcColour[2];

    // Renormalise after the matrix multiply and after the blend.
    teNormal = normalize(normalMatrix * normal);

    vec4 eye4 = modelView * vec4(position, 1.0);
    teEyePosition = eye4.xyz / eye4.w;
    gl_Position = projection * eye4;
}
