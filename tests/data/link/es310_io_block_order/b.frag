#version 310 es
#extension GL_EXT_shader_io_blocks : require
precision mediump float;
out vec4 o;
in B { vec4 c; vec4 a; } b;
void main() { o = b.a + b.c; }
