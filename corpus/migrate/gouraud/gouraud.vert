#version 120
// Gouraud shading with two fixed-function lights: lighting per vertex,
// the colour interpolated. ftransform() gives the fixed-function position.

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec4 colour = vec4(0.0);
    for (int i = 0; i < 2; ++i)
    {
        vec3 toLight = normalize(gl_LightSource[i].position.xyz - eye.xyz);
        colour += gl_LightSource[i].diffuse * gl_FrontMaterial.diffuse * max(dot(n, toLight), 0.0);
    }
    gl_FrontColor = colour;
    gl_Position = ftransform();
}
