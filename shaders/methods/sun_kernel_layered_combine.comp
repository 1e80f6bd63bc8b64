#version 460
// layered, last step: V = product over the K slabs of V_k, each slab's transmittance
// convolved at its own distance t_k (the sat method on the slab's own sun map). The
// product assumes the slabs' transmittances are statistically independent over the sun's
// footprint; it is exact when at most one slab occludes a receiver's footprint, and
// wrong (too dark or too bright) where gaps in different slabs line up or are offset on
// purpose. Unused bindings repeat slab 0 and are not read.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"

layout(local_size_x = 8, local_size_y = 8) in;

// Separate bindings rather than an array: constant indices need no dynamic-indexing feature.
layout(set = 0, binding = 0, r32f) uniform readonly image2D slab0;
layout(set = 0, binding = 1, r32f) uniform readonly image2D slab1;
layout(set = 0, binding = 2, r32f) uniform readonly image2D slab2;
layout(set = 0, binding = 3, r32f) uniform readonly image2D slab3;
layout(set = 0, binding = 4, r32f) uniform readonly image2D slab4;
layout(set = 0, binding = 5, r32f) uniform readonly image2D slab5;
layout(set = 0, binding = 6, r32f) uniform readonly image2D slab6;
layout(set = 0, binding = 7, r32f) uniform readonly image2D slab7;
layout(set = 0, binding = 8, r32f) uniform writeonly image2D visibility;

layout(push_constant) uniform PushBlock { CombinePush pc; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(visibility)))) return;
    int n = pc.slab_count;
    float v = imageLoad(slab0, p).x;
    if (n > 1) v *= imageLoad(slab1, p).x;
    if (n > 2) v *= imageLoad(slab2, p).x;
    if (n > 3) v *= imageLoad(slab3, p).x;
    if (n > 4) v *= imageLoad(slab4, p).x;
    if (n > 5) v *= imageLoad(slab5, p).x;
    if (n > 6) v *= imageLoad(slab6, p).x;
    if (n > 7) v *= imageLoad(slab7, p).x;
    imageStore(visibility, p, vec4(v));
}
