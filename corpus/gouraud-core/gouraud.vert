#version 330 core
// glint: valid
//
// Gouraud shading in the core profile. gl_LightSource and gl_FrontMaterial
// were removed along with fixed-function lighting, so the light and the
// material arrive in a uniform block that the host fills once per frame.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;

layout(std140) uniform Lighting
{
    vec4 lightPosition; // eye space, w = 1 for a point light
    vec4 lightAmbient;
    vec4 lightDiffuse;
    vec4 lightSpecular;
    vec4 materialSpecular;
    float materialShininess;
};

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;

// The colour is computed per vertex; smooth (the default) interpolates it.
smooth out vec4 vColour;

void main()
{
    vec3 n = normalize(normalMatrix * normal);
    vec4 eye4 = modelView * vec4(position, 1.0);
    vec3 eyePosition = eye4.xyz / eye4.w;

    vec3 toLight = normalize(lightPosition.xyz / lightPosition.w - eyePosition);
    vec3 toEye = normalize(-eyePosition);

    vec3 intensity = lightAmbient.rgb * colour.rgb;
    intensity += lightDiffuse.rgb * colour.rgb * max(dot(n, toLight), 0.0);

    float weight = pow(max(dot(reflect(-toLight, n), toEye), 0.0), materialShininess);
    intensity += lightSpecular.rgb * materialSpecular.rgb * weight;

    vColour = vec4(clamp(intensity, 0.0, 1.0), colour.a);
    gl_Position = projection * eye4;
}
