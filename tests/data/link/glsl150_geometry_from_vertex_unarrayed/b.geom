#version 150
layout(points) in;
layout(points, max_vertices = 1) out;
in float c[1];
out float gc;
void main() { gc = c[0]; gl_Position = gl_in[0].gl_Position; EmitVertex(); }
