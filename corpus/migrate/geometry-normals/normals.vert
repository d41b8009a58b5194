#version 120
// Face normals from a geometry shader, vertex half: eye-space positions out.

varying vec3 eyePosition;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePosition = eye.xyz;
    gl_FrontColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
