#version 120
// Stippled lines, fragment half: 16 bits of pattern, `factor` pixels per bit.

uniform int pattern;
uniform float factor;

varying float lineCoord;
varying float lineWidthOut;

// What the application and the geometry half give (for `glint stress`).
// glint: range(pattern, 0, 65535)
// glint: range(factor, 1.0, 4.0)
// glint: range(lineCoord, 0.0, 256.0)
// glint: range(lineWidthOut, 0.5, 4.0)

void main()
{
    float bit = mod(floor(lineCoord / factor), 16.0);
    float mask = mod(floor(float(pattern) / exp2(bit)), 2.0);
    if (mask < 0.5 || lineWidthOut <= 0.0)
        discard;
    gl_FragColor = gl_Color;
}
