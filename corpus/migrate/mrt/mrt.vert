#version 120
// Deferred shading's geometry pass, vertex half.

varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    eyePosition = (gl_ModelViewMatrix * gl_Vertex).xyz;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
