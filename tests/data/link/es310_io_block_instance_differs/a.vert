#version 310 es
#extension GL_EXT_shader_io_blocks : require
out B { vec4 a; } x;
void main() { x.a = vec4(1.0); gl_Position = vec4(0.0); }
