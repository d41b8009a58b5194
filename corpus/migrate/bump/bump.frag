#version 120
// Bump mapping, fragment half: a 3D noise texture perturbs the normal.

uniform sampler3D noise;
uniform vec3 lightDirection;

varying vec3 eyeNormal;

void main()
{
    vec3 bump = texture3D(noise, gl_TexCoord[0].xyz).xyz * 2.0 - 1.0;
    vec3 n = normalize(normalize(eyeNormal) + 0.25 * bump);
    float diffuse = max(dot(n, normalize(lightDirection)), 0.0);
    gl_FragColor = vec4(vec3(diffuse), 1.0);
}
