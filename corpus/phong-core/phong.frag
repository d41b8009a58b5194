#version 330 core
// glint: valid
//
// Core-profile Phong, fragment half. gl_FragColor does not exist in core:
// the shader declares its own output and binds it to draw buffer 0.

struct Light
{
    vec3 position; // eye space
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

uniform Light light;

in VertexData
{
    vec3 eyePosition;
    vec3 normal;
    vec4 colour;
    vec3 specular;
    float shininess;
} fragmentIn;

layout(location = 0) out vec4 fragColour;

void main()
{
    vec3 normal = normalize(fragmentIn.normal);
    vec3 toLight = normalize(light.position - fragmentIn.eyePosition);
    vec3 base = fragmentIn.colour.rgb;

    vec3 intensity = light.ambient * base;

    float dotp = dot(toLight, normal);
    if (dotp > 0.0)
    {
        intensity += light.diffuse * dotp * base;

        vec3 reflected = reflect(-toLight, normal);
        vec3 toEye = normalize(-fragmentIn.eyePosition);
        float weight = pow(max(0.0, dot(reflected, toEye)), fragmentIn.shininess);
        intensity += light.specular * weight * fragmentIn.specular;
    }

    fragColour = vec4(clamp(intensity, 0.0, 1.0), fragmentIn.colour.a);
}
