#version 120
// Deferred shading's geometry pass: three render targets through gl_FragData.

uniform vec4 albedo;
varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    gl_FragData[0] = albedo;
    gl_FragData[1] = vec4(normalize(eyeNormal) * 0.5 + 0.5, 1.0);
    gl_FragData[2] = vec4(eyePosition, 1.0);
}
