#version 330 core
// `gl_PointCoord` as it is: the driver draws each sample as a point one
// pixel wide, placed so that the pixel's centre falls at the sample's
// coordinate (upper-left origin).
out vec4 colour;
void main() {
    colour = vec4(gl_PointCoord, gl_PointCoord.x * gl_PointCoord.y, 1.0);
}
