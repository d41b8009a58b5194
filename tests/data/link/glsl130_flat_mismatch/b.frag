#version 130
in vec4 v;
void main() { gl_FragColor = v; }
