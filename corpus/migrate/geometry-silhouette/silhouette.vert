#version 120
// Silhouette edges, vertex half: eye-space positions for the adjacency test.

varying vec3 eyePosition;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePosition = eye.xyz;
    gl_FrontColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
