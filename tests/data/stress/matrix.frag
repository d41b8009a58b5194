#version 330
// glint: range(angle, 0.0, 6.28)
uniform float angle;
uniform vec2 v;
uniform mat3 m;
in vec3 p;
out vec4 result;
void main() {
    mat2 turn = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    vec2 back = transpose(turn) * (turn * v);
    mat2 identity = mat2(1.0);
    vec3 moved = m * p;
    mat3 twice = m * mat3(2.0);
    result = vec4(identity * v, length(back - v), (twice * p).x - 2.0 * moved.x);
}
