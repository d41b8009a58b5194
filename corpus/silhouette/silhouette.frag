#version 150 core
// glint: valid
//
// Silhouette edges, fragment stage: every edge fragment gets one colour.
// With a single output, the core profile binds it to draw buffer 0.

uniform vec4 edgeColour;
uniform float edgeFade; // 0 = solid, 1 = fade out with depth

out vec4 fragColour;

void main()
{
    // gl_FragCoord.z is the window-space depth in [0, 1].
    float fade = mix(1.0, 1.0 - gl_FragCoord.z, edgeFade);
    fragColour = vec4(edgeColour.rgb, edgeColour.a * fade);

    // Keep the lines slightly in front of the surface they outline, to avoid
    // z-fighting with the mesh drawn in the same depth range.
    gl_FragDepth = gl_FragCoord.z - 1e-5;
}
