#version 120
// Pass-through program, fragment half.

void main()
{
    gl_FragColor = gl_Color;
}
