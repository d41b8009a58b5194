#version 120
#extension GL_EXT_geometry_shader4 : enable
// Face normals: each triangle's normal is computed from its three corners
// and given to all three, for flat shading.

varying in vec3 eyePosition[3];
varying out vec3 faceNormal;

void main()
{
    vec3 n = normalize(cross(eyePosition[1] - eyePosition[0], eyePosition[2] - eyePosition[0]));
    for (int i = 0; i < 3; i++)
    {
        faceNormal = n;
        gl_FrontColor = gl_FrontColorIn[i];
        gl_Position = gl_PositionIn[i];
        EmitVertex();
    }
    EndPrimitive();
}
