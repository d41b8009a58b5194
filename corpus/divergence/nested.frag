#version 330 core
// Nested conditionals on per-fragment data: each level may split the group
// again, and the group runs every path through the nest.

in vec3 vNormal;
in vec2 vUV;
out vec4 fragColour;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 colour = vec3(0.0);
    if (n.z > 0.0)
    {
        if (vUV.x > 0.5) // expect: GL0620, GL0621
        {
            colour = sqrt(abs(n)) * exp(n.z);
        }
        else
        {
            colour = log(abs(n) + 1.0) * exp(-n.z);
        }
    }
    else
    {
        colour = vec3(0.1);
    }
    fragColour = vec4(colour, 1.0);
}
