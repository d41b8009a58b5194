#version 430
layout(points) in;
layout(points, max_vertices = 1) out;
in V { vec4 c; } v[];
out vec4 gc;
void main() { gc = v[0].c; gl_Position = gl_in[0].gl_Position; EmitVertex(); }
