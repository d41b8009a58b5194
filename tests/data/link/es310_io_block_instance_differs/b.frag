#version 310 es
#extension GL_EXT_shader_io_blocks : require
precision mediump float;
out vec4 o;
in B { vec4 a; } y;
void main() { o = y.a; }
