#version 320 es
layout(vertices = 3) out;
in vec3 v[];
out vec3 tv[];
void main() { tv[gl_InvocationID] = v[gl_InvocationID]; gl_TessLevelOuter[0] = 1.0; gl_TessLevelOuter[1] = 1.0; gl_TessLevelOuter[2] = 1.0; gl_TessLevelInner[0] = 1.0; gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position; }
