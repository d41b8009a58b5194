// expect: `#version 130 core` on line 2: profile words (core, compatibility) are allowed only from 1.50
#version 130 core

in vec4 position;

void main()
{
    gl_Position = position;
}
