#version 120
// glint: valid
//
// Phong shading, fragment half: the lighting equation runs once per pixel.
// The light comes from user uniforms rather than gl_LightSource, so only the
// light that is actually used is passed in.

uniform vec3 lightPosition; // eye space
uniform vec3 lightAmbient;
uniform vec3 lightDiffuse;
uniform vec3 lightSpecular;

varying float vShininess;
varying vec3 vSpecular;
varying vec3 vEyePosition;
varying vec3 vNormal;

void main()
{
    // Interpolation shortens the normal: renormalise it per fragment.
    vec3 normal = normalize(vNormal);
    vec3 toLight = normalize(lightPosition - vEyePosition);

    vec3 intensity = lightAmbient * gl_Color.rgb;

    float dotp = dot(toLight, normal);
    // A face turned away from the light gets neither diffuse nor specular.
    // This condition differs between neighbouring fragments, so on a SIMD GPU
    // the group pays for the body whenever any one fragment takes it.
    if (dotp > 0.0)
    {
        intensity += lightDiffuse * dotp * gl_Color.rgb;

        vec3 reflected = reflect(-toLight, normal);
        vec3 toEye = normalize(-vEyePosition);
        // Guard the base of pow: pow(x, y) is undefined for x < 0.
        float weight = pow(max(0.0, dot(reflected, toEye)), vShininess);
        intensity += lightSpecular * weight * vSpecular;
    }

    gl_FragColor = vec4(clamp(intensity, 0.0, 1.0), gl_Color.a);
}
