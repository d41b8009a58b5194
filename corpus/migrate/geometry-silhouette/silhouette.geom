#version 120
#extension GL_EXT_geometry_shader4 : enable
// Silhouette edges with adjacency: an edge is drawn where the triangle faces
// the viewer and its neighbour across that edge faces away.

varying in vec3 eyePosition[6];

float facing(vec3 a, vec3 b, vec3 c)
{
    return cross(b - a, c - a).z;
}

void edge(int from, int to)
{
    gl_FrontColor = gl_FrontColorIn[from];
    gl_Position = gl_PositionIn[from];
    EmitVertex();
    gl_FrontColor = gl_FrontColorIn[to];
    gl_Position = gl_PositionIn[to];
    EmitVertex();
    EndPrimitive();
}

void main()
{
    if (facing(eyePosition[0], eyePosition[2], eyePosition[4]) <= 0.0)
        return;
    if (facing(eyePosition[0], eyePosition[1], eyePosition[2]) < 0.0)
        edge(0, 2);
    if (facing(eyePosition[2], eyePosition[3], eyePosition[4]) < 0.0)
        edge(2, 4);
    if (facing(eyePosition[4], eyePosition[5], eyePosition[0]) < 0.0)
        edge(4, 0);
}
