#version 300 es
precision mediump float;
out vec4 o;
uniform U { highp vec4 a; highp mat4 m; };
void main() { o = m * a; }
