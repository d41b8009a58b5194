#version 330 core
// The if/else of the thesis' listing 2.6 on per-fragment data: neighbouring
// fragments take different sides, so a group that holds both runs both, and
// the branch costs the sum of its sides. (ifelse_uniform.frag is the same
// shader branching on a uniform: it costs the dearer side only.)

in vec3 vNormal;
in vec3 vToLight;
uniform vec3 warm;
uniform vec3 cool;
out vec4 fragColour;

void main()
{
    vec3 n = normalize(vNormal);
    float d = dot(n, normalize(vToLight));
    vec3 colour;
    if (d > 0.0) // expect: GL0620
    {
        colour = warm * pow(d, 8.0) + warm * exp(-d) + sqrt(abs(warm * d));
    }
    else
    {
        colour = cool * pow(-d, 4.0) + cool * exp(d) + sqrt(abs(cool * d));
    }
    fragColour = vec4(colour, 1.0);
}
