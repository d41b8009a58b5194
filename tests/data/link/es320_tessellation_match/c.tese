#version 320 es
layout(triangles) in;
in vec4 tv[];
patch in vec4 p;
out vec4 e;
void main() { e = tv[0] + p; gl_Position = gl_in[0].gl_Position; }
