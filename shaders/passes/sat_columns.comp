#version 460
// Summed-area table, step 2: prefix sums of the row sums down each column. uint32 sums
// may wrap; box differences stay exact (see common/sun_kernel.glsl). T's sums also go
// to a packed buffer for the sat kernel's strips. One invocation per column; both outputs
// transposed and the row sums banded (sat_layout.glsl), so each lane streams.
#extension GL_GOOGLE_include_directive : require
#include "sat_layout.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32ui) uniform readonly uimage2D row_sums;
layout(set = 0, binding = 1, rgba32ui) uniform writeonly uimage2D sat; // height x width
layout(set = 0, binding = 2, std430) writeonly buffer SatT { uint sat_t[]; }; // T alone, sat_t_index()

void main() {
    int x = int(gl_GlobalInvocationID.x);
    ivec2 size = imageSize(row_sums);
    if (x >= size.x) return;
    uvec4 sum = uvec4(0);
    for (int y = 0; y < size.y; ++y) {
        sum += imageLoad(row_sums, row_sums_texel(ivec2(x, y), size));
        imageStore(sat, sat_texel(ivec2(x, y)), sum);
        sat_t[sat_t_index(ivec2(x, y), size)] = sum.x;
    }
}
