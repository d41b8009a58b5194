#version 310 es
#extension GL_EXT_shader_io_blocks : require
void main() { gl_Position = vec4(0.0); }
