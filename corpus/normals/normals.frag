#version 150 core
// glint: valid
//
// Lights each face with its flat geometric normal (Lambert plus ambient).
// The normal is already unit length and, being flat, is not interpolated.

uniform vec3 lightPosition; // eye space
uniform vec3 ambient;

in vec3 gEyePosition;
in vec4 gColour;
flat in vec3 gNormal;

out vec4 fragColour;

void main()
{
    vec3 toLight = normalize(lightPosition - gEyePosition);

    // Faces seen from behind would be lit from the wrong side: flip them.
    vec3 normal = gl_FrontFacing ? gNormal : -gNormal;

    float diffuse = max(dot(normal, toLight), 0.0);
    vec3 colour = gColour.rgb * (ambient + diffuse);

    fragColour = vec4(clamp(colour, 0.0, 1.0), gColour.a);
}
