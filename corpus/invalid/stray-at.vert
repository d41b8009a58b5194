// expect: invalid character `@` on line 7
#version 120

void main()
{
    vec4 position = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_Position = position @ 1.0;
}
