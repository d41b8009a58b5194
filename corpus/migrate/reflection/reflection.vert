#version 120
// Reflection mapping, vertex half: the reflected view vector, in eye space.

varying vec3 reflected;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    reflected = reflect(normalize(eye.xyz), n);
    gl_Position = gl_ProjectionMatrix * eye;
}
