#version 120
// Silhouette edges, fragment half: the edge colour.

void main()
{
    gl_FragColor = gl_Color;
}
