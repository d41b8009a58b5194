#version 430 core
// A work-group reduction with the barrier inside `if (gl_LocalInvocationID.x
// < n)`: only some invocations reach it, which the specification leaves
// undefined (a GPU may hang). ../compute/reduce.comp is the correct form.

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Input { float values[]; };
layout(std430, binding = 1) writeonly buffer Output { float sums[]; };
shared float partial[64];

void main()
{
    uint id = gl_LocalInvocationID.x;
    partial[id] = values[gl_GlobalInvocationID.x];
    barrier();
    for (uint n = 32u; n > 0u; n >>= 1)
    {
        if (id < n)
        {
            partial[id] += partial[id + n];
            barrier(); // expect: GL0601
        }
    }
    if (id == 0u)
    {
        sums[gl_WorkGroupID.x] = partial[0];
    }
}
