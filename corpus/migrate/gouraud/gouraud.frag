#version 120
// Gouraud shading, fragment half: the interpolated colour as it is.

void main()
{
    gl_FragColor = gl_Color;
}
