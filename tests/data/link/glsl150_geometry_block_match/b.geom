#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in V { vec4 c; } v[];
out vec4 gc;
void main() { for (int i = 0; i < 3; i++) { gc = v[i].c; gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }
