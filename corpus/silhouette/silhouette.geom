#version 150 core
// glint reports GL0604 (divergent-emit, info) at the data-dependent emits.
//
// Silhouette detection with GL_TRIANGLES_ADJACENCY: each primitive carries 6
// vertices. Even indices 0, 2, 4 are the triangle itself; odd indices 1, 3, 5
// are the far vertices of the three neighbouring triangles. An edge is on
// the silhouette when the triangle faces the viewer and its neighbour
// across that edge does not.

layout(triangles_adjacency) in;
layout(line_strip, max_vertices = 6) out;

in vec3 vEyePosition[]; // length 6, fixed by triangles_adjacency

bool facesViewer(vec3 a, vec3 b, vec3 c)
{
    // Orthographic-style test on the z of the face normal. Its sign is all
    // we need, so no normalize (and no normalize(vec3(0)) on degenerates).
    return cross(b - a, c - a).z > 0.0;
}

void emitEdge(int from, int to)
{
    gl_Position = gl_in[from].gl_Position;
    EmitVertex();
    gl_Position = gl_in[to].gl_Position;
    EmitVertex();
    EndPrimitive();
}

void main()
{
    vec3 p[6];
    for (int i = 0; i < 6; ++i)
        p[i] = vEyePosition[i];

    // Back faces contribute no edge. Returning early ends this invocation
    // only; the other invocations of the group still run to completion.
    if (!facesViewer(p[0], p[2], p[4]))
        return;

    if (!facesViewer(p[0], p[1], p[2])) emitEdge(0, 2);
    if (!facesViewer(p[2], p[3], p[4])) emitEdge(2, 4);
    if (!facesViewer(p[4], p[5], p[0])) emitEdge(4, 0);
}
