#version 330
flat in int id;
out vec4 o;
void main() { o = vec4(float(id)); }
