// expect: `#version` on line 4 is not first: the declaration on line 2 comes before it
uniform vec4 tint;

#version 330 core

out vec4 fragColour;

void main()
{
    fragColour = tint;
}
