#version 330
out float len;
void main() {
    len = length(gl_FragCoord.xy * 100.0);
}
