#version 430 core
// glint: valid
//
// Work-group sum reduction. Each work group of 256 invocations adds up 512
// input values (two per invocation) in shared memory, then invocation 0
// writes the group's partial sum. A second dispatch (or the host) adds the
// partial sums together.

layout(local_size_x = 256) in;

layout(std430, binding = 0) readonly buffer Input
{
    float values[];
};

layout(std430, binding = 1) writeonly buffer Output
{
    float partialSums[];
};

uniform uint count; // number of valid entries in values[]

shared float scratch[256];

void main()
{
    uint local = gl_LocalInvocationID.x;
    uint base = gl_WorkGroupID.x * 512u + local;

    // Out-of-range reads contribute 0, so count need not be a multiple of 512.
    float a = base < count ? values[base] : 0.0;
    float b = base + 256u < count ? values[base + 256u] : 0.0;
    scratch[local] = a + b;

    // barrier() is reached by every invocation: it sits in uniform control
    // flow (the loop bound depends only on constants). memoryBarrierShared()
    // first makes the shared writes visible, for drivers that read 4.30
    // strictly (barrier() alone orders execution, not memory).
    memoryBarrierShared();
    barrier();

    for (uint stride = 128u; stride > 0u; stride >>= 1)
    {
        if (local < stride)
        {
            scratch[local] += scratch[local + stride];
        }
        // Wait until every partial sum of this step is in shared memory.
        memoryBarrierShared();
        barrier();
    }

    if (local == 0u)
    {
        partialSums[gl_WorkGroupID.x] = scratch[0];
    }
}
