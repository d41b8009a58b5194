#version 120
// glint: valid
//
// Bump mapping, vertex half. Besides the usual eye-space position and
// normal it forwards the object-space position: the fragment shader samples
// a 3D noise texture there, so the bumps stick to the object as it moves.

attribute float materialShininess;

varying float vShininess;
varying vec3 vEyePosition;
varying vec3 vNormal;
varying vec3 vObjectPosition;

void main()
{
    vNormal = gl_NormalMatrix * gl_Normal;

    vec4 eye4 = gl_ModelViewMatrix * gl_Vertex;
    vEyePosition = eye4.xyz / eye4.w;

    // Homogeneous divide, in case the mesh stores w != 1.
    vObjectPosition = gl_Vertex.xyz / gl_Vertex.w;

    vShininess = materialShininess;
    gl_FrontColor = gl_Color;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
