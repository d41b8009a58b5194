#version 120
// glint: valid
//
// Gouraud shading: the lighting equation runs once per vertex and the
// resulting colour is interpolated across the triangle. It uses the built-in
// light and material state (gl_LightSource, gl_FrontMaterial), which exists
// only in the compatibility profile.

const int LIGHT = 0; // only the light we use; an unused light looks white

void main()
{
    // A normal must be renormalised after every matrix multiply.
    vec3 normal = normalize(gl_NormalMatrix * gl_Normal);

    vec4 eye4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 eyePosition = eye4.xyz / eye4.w;

    vec3 lightPosition = gl_LightSource[LIGHT].position.xyz / gl_LightSource[LIGHT].position.w;
    vec3 toLight = normalize(lightPosition - eyePosition);
    vec3 toEye = normalize(-eyePosition);

    vec3 colour = gl_LightSource[LIGHT].ambient.rgb * gl_FrontMaterial.ambient.rgb;

    float diffuse = max(dot(normal, toLight), 0.0);
    colour += gl_LightSource[LIGHT].diffuse.rgb * gl_Color.rgb * diffuse;

    // The specular term guards its base: pow(x, y) is undefined for x < 0.
    vec3 reflected = reflect(-toLight, normal);
    float specular = pow(max(dot(reflected, toEye), 0.0), gl_FrontMaterial.shininess);
    colour += gl_LightSource[LIGHT].specular.rgb * gl_FrontMaterial.specular.rgb * specular;

    gl_FrontColor = vec4(clamp(colour, 0.0, 1.0), gl_Color.a);
    gl_BackColor = vec4(0.0, 0.0, 0.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
