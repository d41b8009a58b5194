#version 330 core
// glint: valid
// sample_in_branch.frag with the lookup moved before the branch: every
// fragment of the quad samples, so the derivatives are defined.

in vec2 vUV;
in float vMask;
uniform sampler2D albedo;
out vec4 fragColour;

void main()
{
    vec4 sampled = texture(albedo, vUV);
    fragColour = vMask > 0.5 ? sampled : vec4(0.0);
}
