#version 460
// separable, pass 1 of 2: for each texel, the row of the transmittance map correlated with
// every term's horizontal factor at the texel's own kernel radius. Terms 0-3 go to
// rows_lo, 4-7 to rows_hi (bound to rows_lo too when the rank is at most 4). A row segment
// that is all open or all opaque (row prefix sums) costs O(k) instead of O(k r).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { SeparablePush pc; };
#include "sun_kernel.glsl"
#include "separable_factors.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, rgba32f) uniform readonly image2D sun_map;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D rows_lo;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D rows_hi;
layout(set = 0, binding = 5, rgba32ui) uniform readonly uimage2D row_sums; // .x: T, 16-bit fixed point; banded

uint row_prefix(int x, int y) { return x < 0 ? 0u : imageLoad(row_sums, row_sums_texel(ivec2(x, y), map_size())).x; }

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    // Below half a texel the centre tap holds the whole factor, as the vertical pass
    // expects of a hard-shadow row.
    float r = max(receiver_at(p).radius, 0.5);
    int reach = tap_reach(r);
    // Taps outside the map carry no weight (pass 2 normalises the same way).
    int d0 = max(-reach, -p.x), d1 = min(reach, map_size().x - 1 - p.x);
    float sums[kMaxRank] = float[](0, 0, 0, 0, 0, 0, 0, 0);
    uint t_sum = row_prefix(p.x + d1, p.y) - row_prefix(p.x + d0 - 1, p.y);
    uint full = uint(d1 - d0 + 1) * 65535u;
    if (t_sum == full) {
        for (int j = 0; j < kRank; ++j) sums[j] = taps_weight(j, kAxisColumns, d0, d1, r);
    } else if (t_sum != 0u) {
        float lower[kMaxRank];
        for (int j = 0; j < kRank; ++j) lower[j] = boundary_cdf(j, kAxisColumns, float(d0) - 0.5, r);
        for (int dx = d0; dx <= d1; ++dx) {
            float t = imageLoad(sun_map, ivec2(p.x + dx, p.y)).w;
            for (int j = 0; j < kRank; ++j) {
                float upper = boundary_cdf(j, kAxisColumns, float(dx) + 0.5, r);
                sums[j] += (upper - lower[j]) * t;
                lower[j] = upper;
            }
        }
    }
    imageStore(rows_lo, p, vec4(sums[0], sums[1], sums[2], sums[3]));
    if (kRank > 4) imageStore(rows_hi, p, vec4(sums[4], sums[5], sums[6], sums[7]));
}
