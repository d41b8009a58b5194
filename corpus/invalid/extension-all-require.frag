// expect: `#extension all : require` on line 3: `all` accepts only `warn` or `disable`
#version 330 core
#extension all : require

out vec4 fragColour;

void main()
{
    fragColour = vec4(1.0);
}
