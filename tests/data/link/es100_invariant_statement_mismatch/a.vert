#version 100
varying vec4 v;
invariant v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
