#version 310 es
#extension GL_EXT_shader_io_blocks : require
precision mediump float;
out vec4 o;
in vec4 a;
void main() { o = a; }
