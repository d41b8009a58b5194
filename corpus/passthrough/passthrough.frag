#version 120
// glint: valid
//
// Pass-through fragment shader: the interpolated colour becomes the pixel.
// A fragment shader replaces fixed-function texturing and fog, so a texture
// is applied here explicitly, and only when the host asks for it.

uniform sampler2D baseTexture;
uniform bool useTexture;

void main()
{
    vec4 colour = gl_Color;

    // useTexture is a uniform: every fragment takes the same side of this
    // branch, so it does not diverge.
    if (useTexture)
    {
        colour *= texture2D(baseTexture, gl_TexCoord[0].st);
    }

    // gl_FragDepth is never written, so the fixed-function depth is kept.
    gl_FragColor = colour;
}
