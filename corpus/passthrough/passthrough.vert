#version 120
// glint: valid
//
// The smallest useful vertex shader in the compatibility profile.
// Installing any vertex shader switches off the fixed-function vertex stage,
// so this shader must redo the two things the fixed pipeline did for us:
// transform the vertex and forward its colour.

uniform float pointScale; // lets the host scale GL_POINTS without touching this file

void main()
{
    // gl_ModelViewProjectionMatrix is built-in state in 1.20; it is removed
    // from the core profile (1.40+), where it becomes a user uniform mat4.
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;

    // Both faces receive the same colour: with GL_VERTEX_PROGRAM_TWO_SIDE off
    // only gl_FrontColor is used, but writing both keeps the shader honest.
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;

    // Texture coordinates are not generated any more either: forward unit 0.
    gl_TexCoord[0] = gl_MultiTexCoord0;

    gl_PointSize = max(1.0, pointScale);
}
