// expect: `#extension GL_FOO_bar : require` on line 3: unknown extension with behaviour `require`
#version 330 core
#extension GL_FOO_bar : require

out vec4 fragColour;

void main()
{
    fragColour = vec4(1.0);
}
