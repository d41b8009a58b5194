// expect: `#version 150 es` on line 2: there is no GLSL ES 1.50 (ES versions are 100, 300, 310, 320)
#version 150 es

in vec4 position;

void main()
{
    gl_Position = position;
}
