#version 330 core
// glint reports GL0603 (non-uniform-texture) at the palette lookup, which
// runs in control flow that depends on the data-dependent exit.
// A Julia set: z <- z^2 + c, iterated until |z| > 2 or the budget runs out.
// The exit is data-dependent: neighbouring fragments leave the loop at
// different steps, and on a SIMD GPU the whole group runs as long as its
// slowest fragment. Points inside the set always run all 400 steps.

const int MAX_ITERATIONS = 400;

uniform vec2 c;           // the Julia constant
uniform sampler1D palette;

in vec2 vPlane;

out vec4 fragColour;

vec2 complexSquare(vec2 z)
{
    return vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y);
}

void main()
{
    vec2 z = vPlane;
    int steps = MAX_ITERATIONS;

    for (int i = 0; i < MAX_ITERATIONS; ++i)
    {
        z = complexSquare(z) + c;
        // dot(z, z) is |z|^2 and never negative: compare with 2^2 = 4
        // instead of taking a square root.
        if (dot(z, z) > 4.0)
        {
            steps = i;
            break;
        }
    }

    if (steps == MAX_ITERATIONS)
    {
        fragColour = vec4(0.0, 0.0, 0.0, 1.0); // inside the set
    }
    else
    {
        float t = float(steps) / float(MAX_ITERATIONS);
        fragColour = vec4(texture(palette, t).rgb, 1.0);
    }
}
