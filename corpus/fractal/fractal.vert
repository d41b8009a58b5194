#version 330 core
// glint: valid
//
// Fractal, vertex stage: a full-screen quad. The position in the complex
// plane is forwarded so that the fragment shader can iterate from it.

layout(location = 0) in vec2 position; // quad corners in [-1, 1]

uniform vec2 centre; // complex-plane point at the middle of the screen
uniform float zoom;  // beyond ~1e4 single-precision floats run out of bits
uniform float aspect;

out vec2 vPlane;

void main()
{
    // Dividing by zoom here, once per vertex, rather than per fragment:
    // the rasteriser interpolates vPlane linearly, which is exact for a quad.
    vPlane = centre + vec2(position.x * aspect, position.y) / zoom;
    gl_Position = vec4(position, 0.0, 1.0);
}
