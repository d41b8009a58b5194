#version 120
// Face normals, fragment half: a headlight on the flat normal.

varying vec3 faceNormal;

void main()
{
    float light = max(faceNormal.z, 0.0);
    gl_FragColor = vec4(gl_Color.rgb * light, gl_Color.a);
}
