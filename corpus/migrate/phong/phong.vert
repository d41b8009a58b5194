#version 120
// Phong shading, vertex half, in the fixed-function style of GLSL 1.20:
// positions and normals come from the built-in attributes and matrices.

varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePosition = eye.xyz / eye.w;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
