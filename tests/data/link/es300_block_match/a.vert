#version 300 es
uniform U { vec4 a; mat4 m; };
void main() { gl_Position = m * a; }
