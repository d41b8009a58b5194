#version 310 es
#extension GL_EXT_shader_io_blocks : require
precision mediump float;
out vec4 o;
in B { vec3 a; } b;
void main() { o = vec4(b.a, 1.0); }
