#version 330
// Arrays and structs through the evaluator: declarations, constructors,
// indexing, members, assignment, `.length()`, and user functions.
struct Sample { vec2 offset; float weight; };
uniform Sample taps[3];
uniform float gain;
in vec2 uv;
out vec4 result;

const float scale[3] = float[3](0.5, 0.25, 0.125);

float total(Sample s[3]) {
    float sum = 0.0;
    for (int i = 0; i < s.length(); ++i) {
        sum += s[i].weight * scale[i];
    }
    return sum;
}

void shift(inout Sample s, in vec2 by) {
    s.offset += by;
    s.weight = s.weight * 2.0;
}

void main() {
    Sample copies[3] = taps;
    shift(copies[1], uv);
    Sample one = Sample(vec2(gain, 1.0), gain * 0.5);
    copies[2] = one;
    copies[0].offset.y = uv.x;
    float w[2];
    w[0] = total(copies);
    w[1] = float(copies.length()) + float(w.length());
    result = vec4(copies[1].offset + copies[0].offset, w[0], w[1]);
    if (copies[2] == one) {
        result.w += 1.0;
    }
}
