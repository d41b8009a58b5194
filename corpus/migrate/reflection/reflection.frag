#version 120
// Reflection mapping, fragment half: a cube map looked up along the reflection.

uniform samplerCube environment;
varying vec3 reflected;

void main()
{
    gl_FragColor = textureCube(environment, reflected);
}
