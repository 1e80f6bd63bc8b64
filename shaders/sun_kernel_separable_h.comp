#version 460
// separable, pass 1 of 2: for each texel, the row of the transmittance map correlated with
// every term's horizontal factor at the texel's own kernel radius. Terms 0-3 go to
// rows_lo, 4-7 to rows_hi (bound to rows_lo too when the rank is at most 4).
#extension GL_GOOGLE_include_directive : require
#include "sun_kernel.glsl"
#include "separable_factors.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, rgba32f) uniform readonly image2D sun_map;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D rows_lo;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D rows_hi;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    // Below half a texel the centre tap holds the whole factor, as the vertical pass
    // expects of a hard-shadow row.
    float r = max(receiver_at(p).radius, 0.5);
    int reach = tap_reach(r), rank = factor_rank();
    float sums[kMaxRank] = float[](0, 0, 0, 0, 0, 0, 0, 0);
    for (int dx = -reach; dx <= reach; ++dx) {
        int x = p.x + dx;
        if (x < 0 || x >= map_size().x) continue; // outside the map: no weight (see pass 2)
        float t = imageLoad(sun_map, ivec2(x, p.y)).w;
        for (int j = 0; j < rank; ++j) sums[j] += tap_weight(j, kAxisColumns, dx, r) * t;
    }
    imageStore(rows_lo, p, vec4(sums[0], sums[1], sums[2], sums[3]));
    if (rank > 4) imageStore(rows_hi, p, vec4(sums[4], sums[5], sums[6], sums[7]));
}
