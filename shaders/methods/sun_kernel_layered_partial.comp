#version 460
// layered where exactly one slab is partial over a receiver's kernel (listed by
// kernel.layered_classify): V = the other slabs' factors times that slab's span kernel
// (sun_spans.glsl, exactly kernel.sat's V_k on the slab's row sums): prod_k V_k, exact.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { JointPush pc; };
#include "sun_kernel.glsl"
#include "layered_slabs.glsl"

layout(local_size_x = 64) in;

// The span kernel (sun_spans.glsl) on slab `spans_slab`: rows from its row prefix sums,
// strips from its T SAT, the same integer sums as kernel.sat's.
int spans_slab = 0;
uint spans_row_sum(int x0, int x1, int y) {
    return slab_row_prefix(spans_slab, x1, y) - slab_row_prefix(spans_slab, x0 - 1, y);
}
uint spans_box_sum(int x0, int y0, int x1, int y1) { return slab_t_box_sum(spans_slab, ivec2(x0, y0), ivec2(x1, y1)); }
#define KOMOREBI_SPANS_BINDING 10
#include "sun_spans.glsl"

// V at the texel of record i.
void evaluate(uint i) {
    uvec4 record = records[record_index(kPartialWork, i)];
    ivec2 p = unpack_texel(record.x);
    spans_slab = int(record.y);
    float v = uintBitsToFloat(record.w) * blended_spans_visibility(p, uintBitsToFloat(record.z));
    imageStore(visibility, p, vec4(v));
}

void main() {
    uint stride = gl_NumWorkGroups.x * kListGroup;
    for (uint i = gl_GlobalInvocationID.x; i < work[kPartialWork + 3u]; i += stride)
        evaluate(i);
}
