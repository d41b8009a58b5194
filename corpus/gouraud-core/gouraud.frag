#version 330 core
// glint: valid
//
// Gouraud shading in the core profile, fragment half: the colour was lit
// per vertex and arrives interpolated. Fog is no longer built-in state, so
// its parameters are plain uniforms.

uniform vec3 fogColour;
uniform float fogStart;
uniform float fogEnd;

smooth in vec4 vColour;

layout(location = 0) out vec4 fragColour;

void main()
{
    // Eye-space distance recovered from window-space depth and 1/w.
    float distance = gl_FragCoord.z / gl_FragCoord.w;
    float fog = clamp((fogEnd - distance) / (fogEnd - fogStart), 0.0, 1.0);

    fragColour = vec4(mix(fogColour, vColour.rgb, fog), vColour.a);
}
