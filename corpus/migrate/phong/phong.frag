#version 120
// Phong shading, fragment half: one light, the front material.

varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 toLight = normalize(gl_LightSource[0].position.xyz - eyePosition);
    vec3 toEye = normalize(-eyePosition);
    float diffuse = max(dot(n, toLight), 0.0);
    float specular = pow(max(dot(reflect(-toLight, n), toEye), 0.0), gl_FrontMaterial.shininess);
    vec4 colour = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse * diffuse
                + gl_LightSource[0].specular * specular;
    gl_FragColor = vec4(colour.rgb, 1.0);
}
