#version 120
// glint: valid
//
// The fragment half of Gouraud shading does no lighting at all: the colour
// computed per vertex arrives already interpolated in gl_Color.
// Fog is fixed-function fragment work, so it is redone here (linear fog).

uniform bool fogEnabled;

void main()
{
    vec4 colour = gl_Color;

    if (fogEnabled)
    {
        // gl_FragCoord.z / gl_FragCoord.w recovers the eye-space distance.
        float distance = gl_FragCoord.z / gl_FragCoord.w;
        float fog = (gl_Fog.end - distance) * gl_Fog.scale;
        colour.rgb = mix(gl_Fog.color.rgb, colour.rgb, clamp(fog, 0.0, 1.0));
    }

    gl_FragColor = colour;
}
