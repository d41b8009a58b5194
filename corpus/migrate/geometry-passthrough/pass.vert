#version 120
// Pass-through program, vertex half: transform, forward the colour.

void main()
{
    gl_FrontColor = gl_Color;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
