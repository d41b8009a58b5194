#version 330
// The matrix built-ins: inverse, determinant, transpose, outerProduct,
// matrixCompMult (GLSL 4.60 §8.6).
uniform vec4 a;
uniform vec3 b;
in vec2 c;
out vec4 result;

void main() {
    mat2 m = mat2(a.x + 2.0, a.y, a.z, a.w + 2.0);
    mat3 n = mat3(vec3(b.x + 3.0, b.y, 0.5), vec3(b.z, 3.0, c.x), vec3(c.y, 0.25, 3.0 - b.x));
    mat3x2 o = outerProduct(c, b);
    mat2x3 t = transpose(o);
    vec2 p = inverse(m) * c;
    vec3 q = inverse(n) * b;
    mat2 k = matrixCompMult(m, mat2(a.x, a.y, a.z, a.w));
    result = vec4(p.x + q.z, determinant(m) + determinant(n), (t * c).y + k[1][0], o[2][1]);
}
