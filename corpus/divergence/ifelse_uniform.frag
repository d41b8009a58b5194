#version 330 core
// glint: valid
// The same if/else as ifelse_data.frag, on a uniform: every invocation of a
// draw takes the same side, so the branch costs only the side taken.

in vec3 vNormal;
in vec3 vToLight;
uniform vec3 warm;
uniform vec3 cool;
uniform bool warmSide;
out vec4 fragColour;

void main()
{
    vec3 n = normalize(vNormal);
    float d = dot(n, normalize(vToLight));
    vec3 colour;
    if (warmSide)
    {
        colour = warm * pow(abs(d), 8.0) + warm * exp(-d) + sqrt(abs(warm * d));
    }
    else
    {
        colour = cool * pow(abs(d), 4.0) + cool * exp(d) + sqrt(abs(cool * d));
    }
    fragColour = vec4(colour, 1.0);
}
