#version 120
// glint: valid
//
// Phong shading, vertex half: no lighting here. The shader forwards what the
// fragment shader needs to light every pixel: the eye-space position, the
// normal and the per-vertex material. Fragment shaders cannot read
// attributes, so the material attributes are copied into varyings.

attribute float materialShininess;
attribute vec3 materialSpecular;

varying float vShininess;
varying vec3 vSpecular;
varying vec3 vEyePosition;
varying vec3 vNormal;

void main()
{
    // Not normalised here: interpolation would denormalise it anyway, so the
    // fragment shader normalises it once.
    vNormal = gl_NormalMatrix * gl_Normal;

    vec4 eye4 = gl_ModelViewMatrix * gl_Vertex;
    vEyePosition = eye4.xyz / eye4.w;

    vShininess = materialShininess;
    vSpecular = materialSpecular;

    gl_FrontColor = gl_Color;
    gl_BackColor = vec4(0.0, 0.0, 0.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
