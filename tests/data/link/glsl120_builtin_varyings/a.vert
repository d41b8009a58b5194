#version 120
varying vec3 n;
void main() { gl_FrontColor = gl_Color; n = gl_Normal; gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }
