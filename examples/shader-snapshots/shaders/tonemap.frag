#version 330 core
// A clean shader: its snapshot says so.
uniform sampler2D hdr;
uniform float exposure;
in vec2 uv;
out vec4 color;

void main()
{
    vec3 c = texture(hdr, uv).rgb * exposure;
    color = vec4(c / (c + vec3(1.0)), 1.0);
}
