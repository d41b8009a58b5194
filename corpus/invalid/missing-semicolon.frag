// expect: syntax error, missing `;` at the end of line 8 (reported at line 9, `gl_FragColor`)
#version 120

uniform vec4 tint;

void main()
{
    vec4 colour = tint * 0.5
    gl_FragColor = colour;
}
