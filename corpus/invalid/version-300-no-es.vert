// expect: `#version 300` on line 2: 300 exists only as `300 es`; there is no desktop GLSL 3.00
#version 300

in vec4 position;

void main()
{
    gl_Position = position;
}
