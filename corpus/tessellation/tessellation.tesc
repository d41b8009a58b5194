#version 400 core
// glint: valid
//
// Tessellation control: runs once per output vertex of the patch. The
// layout below is required; 3 is also the length of every per-vertex
// output array.

layout(vertices = 3) out;

uniform float tessLevelInner;
uniform float tessLevelOuter;

in vec3 vPosition[];
in vec3 vNormal[];
in vec4 vColour[];

out vec3 tcPosition[];
out vec3 tcNormal[];
out vec4 tcColour[];

void main()
{
    // Each invocation writes only its own slot, indexed by gl_InvocationID.
    tcPosition[gl_InvocationID] = vPosition[gl_InvocationID];
    tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
    tcColour[gl_InvocationID] = vColour[gl_InvocationID];

    // The tessellation levels are patch-wide: one invocation writes them.
    // The condition depends on gl_InvocationID, but the levels come from
    // uniforms, so every invocation would have written the same values.
    if (gl_InvocationID == 0)
    {
        gl_TessLevelInner[0] = tessLevelInner;
        gl_TessLevelOuter[0] = tessLevelOuter;
        gl_TessLevelOuter[1] = tessLevelOuter;
        gl_TessLevelOuter[2] = tessLevelOuter;
    }
}
