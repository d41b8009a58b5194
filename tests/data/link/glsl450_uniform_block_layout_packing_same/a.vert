#version 450
layout(std140, binding = 0) uniform Scene { mat4 view; vec4 light; };
void main() { gl_Position = view * light; }
