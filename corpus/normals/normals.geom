#version 150 core
// glint: valid
//
// Face normals from a geometry shader. In 1.50 core the geometry stage is
// configured with layout qualifiers: a triangle in (3 vertices, the length
// of every per-vertex input array) and at most 3 vertices out.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vEyePosition[]; // sized 3 by layout(triangles)
in vec4 vColour[];

out vec3 gEyePosition;
out vec4 gColour;
flat out vec3 gNormal; // one normal for the whole face: do not interpolate

vec3 faceNormal(vec3 a, vec3 b, vec3 c)
{
    vec3 edge1 = b - a;
    vec3 edge2 = c - a;
    vec3 n = cross(edge1, edge2);
    // A degenerate triangle gives n == vec3(0), and normalize(vec3(0)) is
    // undefined (NaN on most GPUs): return a fixed normal instead.
    float len2 = dot(n, n);
    return len2 > 1e-12 ? n * inversesqrt(len2) : vec3(0.0, 0.0, 1.0);
}

void main()
{
    vec3 normal = faceNormal(vEyePosition[0], vEyePosition[1], vEyePosition[2]);

    for (int i = 0; i < 3; ++i)
    {
        gl_Position = gl_in[i].gl_Position;
        gEyePosition = vEyePosition[i];
        gColour = vColour[i];
        // Outputs are undefined after EmitVertex, so every output is written
        // again before each emit, the flat normal included.
        gNormal = normal;
        EmitVertex();
    }
    EndPrimitive();
}
