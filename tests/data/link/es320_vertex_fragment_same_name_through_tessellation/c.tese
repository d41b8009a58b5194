#version 320 es
layout(triangles) in;
in vec3 tv[];
out vec4 v;
void main() { v = vec4(tv[0], 1.0); gl_Position = gl_in[0].gl_Position; }
