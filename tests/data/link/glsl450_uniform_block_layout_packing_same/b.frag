#version 450
layout(std140, binding = 0) uniform Scene { mat4 view; vec4 light; };
out vec4 o;
void main() { o = view * light; }
