#version 330 core
// glint: valid
//
// Environment mapping, fragment half. A cube map lookup uses only the
// direction of the reflected ray: the environment is treated as infinitely
// far away, so a nearby object does not shift as the surface moves.

uniform samplerCube environment;
uniform vec3 cameraPosition; // world space
uniform float reflectivity;  // 0 = base colour only, 1 = perfect mirror
uniform vec3 baseColour;

in vec3 vWorldPosition;
in vec3 vWorldNormal;

out vec4 fragColour;

void main()
{
    vec3 incident = normalize(vWorldPosition - cameraPosition);
    // reflect(I, N) expects a unit N: the interpolated normal is not one.
    vec3 normal = normalize(vWorldNormal);
    vec3 ray = reflect(incident, normal);

    // In 3.30 core the overloaded texture() replaces textureCube().
    vec3 environmentColour = texture(environment, ray).rgb;

    fragColour = vec4(mix(baseColour, environmentColour, reflectivity), 1.0);
}
