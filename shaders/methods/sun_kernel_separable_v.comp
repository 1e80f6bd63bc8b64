#version 460
// separable, pass 2 of 2: V(p) = sum over dy and terms j of row_j(dy) * H_j(x, y + dy),
// normalised by the same sum over an all-open map at p's radius. The approximation: the
// row sums H_j(x, y + dy) were made at the radius of the texel they belong to, not at p's,
// so V is exact (up to the rank's error) only where the radius is locally constant.
// A receiver whose whole footprint is open or opaque gets 1 or 0 exactly from one SAT box.
// V is not clamped: low ranks ring and may leave [0, 1] (the tests measure by how much).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { SeparablePush pc; };
#include "sun_kernel.glsl"
#include "separable_factors.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, rgba32f) uniform readonly image2D sun_map;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D rows_lo;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D rows_hi;
layout(set = 0, binding = 5, r32f) uniform writeonly image2D visibility;

float separable_visibility(ivec2 p, float r) {
    int reach = tap_reach(r);
    // The horizontal weight that falls inside the map at p's radius, per term, and the
    // lower boundary of the first vertical tap inside the map.
    int dx0 = max(-reach, -p.x), dx1 = min(reach, map_size().x - 1 - p.x);
    int dy0 = max(-reach, -p.y), dy1 = min(reach, map_size().y - 1 - p.y);
    float open_rows[kMaxRank], lower[kMaxRank];
    for (int j = 0; j < kRank; ++j) {
        open_rows[j] = taps_weight(j, kAxisColumns, dx0, dx1, r);
        lower[j] = boundary_cdf(j, kAxisRows, float(dy0) - 0.5, r);
    }
    float num = 0.0, den = 0.0;
    for (int dy = dy0; dy <= dy1; ++dy) {
        int y = p.y + dy;
        vec4 lo = imageLoad(rows_lo, ivec2(p.x, y));
        vec4 hi = kRank > 4 ? imageLoad(rows_hi, ivec2(p.x, y)) : vec4(0.0);
        float h[kMaxRank] = float[](lo.x, lo.y, lo.z, lo.w, hi.x, hi.y, hi.z, hi.w);
        for (int j = 0; j < kRank; ++j) {
            float upper = boundary_cdf(j, kAxisRows, float(dy) + 0.5, r);
            float w = upper - lower[j];
            lower[j] = upper;
            num += w * h[j];
            den += w * open_rows[j];
        }
    }
    return den > 0.0 ? num / den : 0.0;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    Receiver rc = receiver_at(p);
    float v;
    if (rc.open || rc.radius < 0.5) {
        v = imageLoad(sun_map, p).w; // hard shadow is exact enough below half a texel, as brute
    } else {
        int reach = tap_reach(rc.radius);
        uint t_sum = box_sum(p - reach, p + reach).x;
        uint full = box_area(p - reach, p + reach) * 65535u;
        v = t_sum == 0u ? 0.0 : t_sum == full ? 1.0 : separable_visibility(p, rc.radius);
    }
    imageStore(visibility, p, vec4(v));
}
