#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in V { vec3 c; } v[];
out vec4 gc;
void main() { for (int i = 0; i < 3; i++) { gc = vec4(v[i].c, 1.0); gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }
