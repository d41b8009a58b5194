// expect: `#extension GL_ARB_explicit_attrib_location : sometimes` on line 3: behaviour must be require, enable, warn or disable
#version 150 core
#extension GL_ARB_explicit_attrib_location : sometimes

layout(location = 0) in vec4 position;

void main()
{
    gl_Position = position;
}
