#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 c[];
out vec4 gc;
void main() { for (int i = 0; i < 3; i++) { gc = c[i]; gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }
