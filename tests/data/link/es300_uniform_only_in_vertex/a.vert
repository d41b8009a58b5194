#version 300 es
uniform mat4 mvp;
in vec4 p;
void main() { gl_Position = mvp * p; }
