#version 130
// Deprecated builtins: warnings, each with its fix.
attribute vec3 position;
varying vec2 uv;

void main()
{
    uv = position.xy * 0.5 + 0.5;
    gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0);
}
