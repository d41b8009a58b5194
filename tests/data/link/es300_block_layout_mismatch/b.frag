#version 300 es
precision mediump float;
out vec4 o;
uniform U { layout(column_major) highp mat4 m; };
void main() { o = m[0]; }
