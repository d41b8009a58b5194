#version 120
// glint: valid
//
// Bump mapping, fragment half: a 3D noise texture perturbs the normal before
// lighting. The normal is normalised twice: once after interpolation, so the
// perturbation has the same weight everywhere, and once after adding it.

uniform sampler3D noise;   // RGB noise in [0, 1]
uniform float noiseScale;  // texture repeats per object-space unit
uniform float bumpHeight;  // strength of the perturbation
uniform vec3 lightPosition; // eye space

varying float vShininess;
varying vec3 vEyePosition;
varying vec3 vNormal;
varying vec3 vObjectPosition;

void main()
{
    // Map noise from [0, 1] to [-1, 1] before scaling it.
    vec3 bump = (texture3D(noise, vObjectPosition * noiseScale).xyz * 2.0 - 1.0) * bumpHeight;
    vec3 normal = normalize(normalize(vNormal) + bump);

    vec3 toLight = normalize(lightPosition - vEyePosition);
    vec3 toEye = normalize(-vEyePosition);

    float diffuse = max(dot(normal, toLight), 0.0);
    float specular = pow(max(dot(reflect(-toLight, normal), toEye), 0.0), vShininess);

    vec3 colour = gl_Color.rgb * (0.1 + diffuse) + vec3(specular);
    gl_FragColor = vec4(clamp(colour, 0.0, 1.0), gl_Color.a);
}
