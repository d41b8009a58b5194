#version 330
flat out int id;
void main() { id = gl_VertexID; gl_Position = vec4(0.0); }
