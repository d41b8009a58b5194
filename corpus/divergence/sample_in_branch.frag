#version 330 core
// A mipmapped texture sampled inside a branch on a varying: in fragments
// where the group splits, the implicit derivatives that pick the mipmap
// level are undefined. Sample before the branch, or give the level.

in vec2 vUV;
in float vMask;
uniform sampler2D albedo;
out vec4 fragColour;

void main()
{
    vec4 colour = vec4(0.0);
    if (vMask > 0.5)
    {
        colour = texture(albedo, vUV); // expect: GL0603
    }
    fragColour = colour;
}
