#version 330 core
// A colour output and `gl_FragDepth`, read from the depth attachment. The
// written depth leaves [0, 1] for some samples: the depth buffer clamps it.
uniform float bias; // glint: range(bias, -1.0, 1.0)
in float shade;
out vec4 colour;
void main() {
    colour = vec4(shade, bias, 0.0, 1.0);
    gl_FragDepth = gl_FragCoord.z * shade + bias;
}
