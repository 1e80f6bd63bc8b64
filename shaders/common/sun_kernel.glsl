// Shared by the sun-kernel methods: summed-area-table box sums and each receiver texel's
// distance t to its occluders. The including shader declares its push block `pc` first
// (kernel_push.h); every kernel push struct starts with ls, tan_alpha and max_radius.
//
// The SAT holds per texel, as 16-bit fixed point, (T, w, w * h / d_range, 0) where
// w = min(total opacity, 1) and h the casters' mean height above the ground along L: exact in uint32 with wrap-around differences while a box
// holds at most 65536 texels (radius <= 127), whatever the map's size.
#ifndef KOMOREBI_SUN_KERNEL_GLSL
#define KOMOREBI_SUN_KERNEL_GLSL

#include "komorebi/limits.h"
#include "light_space.glsl"
#include "sat_layout.glsl"

const float kFixedOne = 65535.0;
const int kMaxRadius = KOMOREBI_MAX_KERNEL_RADIUS;

layout(set = 0, binding = 0, rgba32ui) uniform readonly uimage2D sat; // transposed: sat_texel()

ivec2 map_size() { return ivec2(pc.ls.map.xy); }

uvec4 sat_at(ivec2 p) {
    if (p.x < 0 || p.y < 0) return uvec4(0);
    return imageLoad(sat, sat_texel(min(p, map_size() - 1)));
}

// Sum over the texels of [lo, hi] (inclusive) that lie inside the map.
uvec4 box_sum(ivec2 lo, ivec2 hi) {
    lo = max(lo, ivec2(0));
    hi = min(hi, map_size() - 1);
    if (hi.x < lo.x || hi.y < lo.y) return uvec4(0);
    return sat_at(hi) - sat_at(ivec2(lo.x - 1, hi.y)) - sat_at(ivec2(hi.x, lo.y - 1)) + sat_at(lo - 1);
}

uint box_area(ivec2 lo, ivec2 hi) {
    lo = max(lo, ivec2(0));
    hi = min(hi, map_size() - 1);
    if (hi.x < lo.x || hi.y < lo.y) return 0u;
    return uint(hi.x - lo.x + 1) * uint(hi.y - lo.y + 1);
}

// What a receiver texel needs: its kernel radius in texels (0 without occluders) and a
// flag set when no caster lies within its largest possible kernel.
struct Receiver {
    float radius;
    bool open;
};

// Ground receivers: t is the casters' opacity-weighted mean height above the ground (along
// L, each on its own texel's ray) over the largest kernel the receiver could have (a
// blocker search, as PCSS does, but exact and O(1) through the SAT). The receiver's own
// depth only bounds that kernel.
// Split in two so that a shader holding several SATs (layered's joint pass) can run the
// same search on each: the search box's half-size, then the receiver from its box sum.
int search_radius(ivec2 p) {
    float d_recv = ground_depth(pc.ls, texel_centre(pc.ls, p)) - pc.ls.map.z;
    float t_max = max(pc.ls.map.w - d_recv, 0.0);
    return clamp(int(ceil(t_max * pc.tan_alpha / pc.ls.L_texel.w)), 0, kMaxRadius);
}

Receiver receiver_from_search(uvec4 s) {
    Receiver r;
    r.open = s.y == 0u;
    float t = s.y == 0u ? 0.0 : float(s.z) / float(s.y) * pc.ls.map.w;
    r.radius = min(t * pc.tan_alpha / pc.ls.L_texel.w, pc.max_radius);
    return r;
}

Receiver receiver_at(ivec2 p) {
    int search = search_radius(p);
    return receiver_from_search(box_sum(p - search, p + search));
}

#endif
