// expect: three syntax errors: line 8 (missing `;`, seen at the `}` on line 9), line 13 (extra `)`), line 18 (`else` without `if`)
#version 330 core

out vec4 fragColour;

float brightness(vec3 c)
{
    return dot(c, vec3(0.2126, 0.7152, 0.0722))
}

vec3 tonemap(vec3 c)
{
    return c / (c + vec3(1.0)));
}

void main()
{
    else { fragColour = vec4(0.0); }
    fragColour = vec4(tonemap(vec3(brightness(vec3(1.0)))), 1.0);
}
