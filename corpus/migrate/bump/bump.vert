#version 120
// Bump mapping, vertex half: the object-space position is the 3D noise
// coordinate, through the texture matrix.

varying vec3 eyeNormal;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
