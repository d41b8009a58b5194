#version 120
varying vec3 n;
uniform sampler2D s;
void main() { gl_FragColor = gl_Color * texture2D(s, gl_TexCoord[0].xy) * n.x; }
