#version 300 es
uniform U { layout(row_major) mat4 m; };
void main() { gl_Position = m[0]; }
