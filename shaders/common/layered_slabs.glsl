// layered's slabs and work lists, shared by its three list-making and list passes (one binding list,
// methods/layered.cpp): kernel.layered_classify tests every slab at each receiver texel,
// writes V where no slab is partial and appends the other texels to one of two lists;
// kernel.layered_partial (one partial slab: its span kernel) and kernel.layered_joint (two
// or more: the joint integral) each run over their own list only.
//
// Why three passes and not one with branches: a CPU driver (lavapipe) runs a shader's
// branches under a lane mask, never skipping one, and every loop body at least once, so
// each texel paid for the joint integral and the span kernel whether it took them or not
// (the joint pass spent ~0.2 s of its ~1 s on texels that return at once). Lists make each
// pass's code the code its texels take; a GPU gains the same coherence.
//
// Before including: the push block `pc` (JointPush) and sun_kernel.glsl (binding 0 is
// slab 0's SAT).
#ifndef KOMOREBI_LAYERED_SLABS_GLSL
#define KOMOREBI_LAYERED_SLABS_GLSL

// Separate bindings rather than arrays: constant indices need no dynamic-indexing feature.
layout(set = 0, binding = 1, rgba32ui) uniform readonly uimage2D sat1;
layout(set = 0, binding = 2, rgba32ui) uniform readonly uimage2D sat2;
layout(set = 0, binding = 3, rgba32ui) uniform readonly uimage2D sat3;
layout(set = 0, binding = 4, rgba32ui) uniform readonly uimage2D sat4;
layout(set = 0, binding = 5, rgba32ui) uniform readonly uimage2D sat5;
layout(set = 0, binding = 6, rgba32ui) uniform readonly uimage2D sat6;
layout(set = 0, binding = 7, rgba32ui) uniform readonly uimage2D sat7;
// The sun's shape over its 2 alpha square, cells x cells, row 0 on the zenith side.
layout(set = 0, binding = 8, std430) readonly buffer Shape { float shape_cells[]; };
layout(set = 0, binding = 9, r32f) uniform writeonly image2D visibility;
// Bindings 10-12: the span tables (sun_spans.glsl); 13: the view's tile marks (kernel_tiles.glsl).
// Every slab's T row prefix sums (kernel.layered_rows.k; y * width + x) and T SAT
// (kernel.layered_columns.k; sat_t_index()), slab k's from k * pc.slab_stride: one buffer
// each, indexed by slab, where a binding per slab would need a branch per read.
layout(set = 0, binding = 14, std430) readonly buffer SlabRowT { uint slab_row_t[]; };
layout(set = 0, binding = 15, std430) readonly buffer SlabSatT { uint slab_sat_t[]; };
// The work lists and their dispatches, one buffer: work[0..3] = (groups, 1, 1, records)
// for the list of texels with one partial slab, work[4..7] the same for those with two or
// more (VkDispatchIndirectCommand + a count; zeroed each frame); then the records, one a
// texel, the first list's from 0 and the second's from the map's texel count:
// (x | y << 16, slab, radius bits, factor bits) for one partial slab,
// (x | y << 16, factor bits, partial slabs 3 bits each, their count) for two or more.
// Only the classify pass (KOMOREBI_LAYERED_LISTS_WRITE) writes it.
#ifdef KOMOREBI_LAYERED_LISTS_WRITE
#define KOMOREBI_LISTS_ACCESS
#else
#define KOMOREBI_LISTS_ACCESS readonly
#endif
layout(set = 0, binding = 16, std430) KOMOREBI_LISTS_ACCESS buffer Lists {
    uint work[8];
    uvec4 records[];
};
// Every slab's T at a texel, 16-bit fixed point, two slabs a word (kernel.layered_pack):
// the joint integral's transmittance, one load for any slab.
layout(set = 0, binding = 17, rgba32ui) uniform readonly uimage2D slab_t_packed;

#include "komorebi/limits.h"
const int kMaxSlabs = KOMOREBI_MAX_SLABS;
const uint kListGroup = 64u; // the list passes' local size
// A list's dispatch is capped at the work-group count every device allows (65535 along x);
// each invocation then takes every kListGroup * groups-th record from its own.
const uint kMaxListGroups = 65535u;
uint list_groups(uint records) { return min((records + kListGroup - 1u) / kListGroup, kMaxListGroups); }

uvec4 slab_sat(int k, ivec2 p) {
    if (p.x < 0 || p.y < 0) return uvec4(0);
    p = sat_texel(min(p, map_size() - 1));
    switch (k) {
    case 0: return imageLoad(sat, p);
    case 1: return imageLoad(sat1, p);
    case 2: return imageLoad(sat2, p);
    case 3: return imageLoad(sat3, p);
    case 4: return imageLoad(sat4, p);
    case 5: return imageLoad(sat5, p);
    case 6: return imageLoad(sat6, p);
    default: return imageLoad(sat7, p);
    }
}

// Slab k's T at texel p (kernel.layered_pack's image).
float slab_transmittance(int k, ivec2 p) {
    return unpackUnorm2x16(imageLoad(slab_t_packed, p)[k >> 1])[k & 1];
}

// box_sum of sun_kernel.glsl on slab k's SAT (T, w, w h), for the blocker search.
uvec4 slab_box_sum(int k, ivec2 lo, ivec2 hi) {
    lo = max(lo, ivec2(0));
    hi = min(hi, map_size() - 1);
    if (hi.x < lo.x || hi.y < lo.y) return uvec4(0);
    return slab_sat(k, hi) - slab_sat(k, ivec2(lo.x - 1, hi.y)) - slab_sat(k, ivec2(hi.x, lo.y - 1)) +
           slab_sat(k, lo - 1);
}

// Slab k's T summed over row y up to column x (x >= -1 and inside the map).
uint slab_row_prefix(int k, int x, int y) {
    return x < 0 ? 0u : slab_row_t[k * pc.slab_stride + y * map_size().x + x];
}

// Slab k's T at texel p, 16-bit fixed point (as the SAT holds it).
uint slab_t(int k, ivec2 p) { return slab_row_prefix(k, p.x, p.y) - slab_row_prefix(k, p.x - 1, p.y); }

// Slab k's T summed over the texels of [lo, hi] (inclusive) that lie inside the map: box_sum
// of sun_kernel.glsl on the slab's T SAT (uint32 wrap-around, as there).
uint slab_t_sat(int k, int x, int y) {
    return x < 0 || y < 0 ? 0u : slab_sat_t[k * pc.slab_stride + sat_t_index(ivec2(x, y), map_size())];
}
uint slab_t_box_sum(int k, ivec2 lo, ivec2 hi) {
    lo = max(lo, ivec2(0));
    hi = min(hi, map_size() - 1);
    if (hi.x < lo.x || hi.y < lo.y) return 0u;
    return slab_t_sat(k, hi.x, hi.y) - slab_t_sat(k, lo.x - 1, hi.y) - slab_t_sat(k, hi.x, lo.y - 1) +
           slab_t_sat(k, lo.x - 1, lo.y - 1);
}

// Slab k's receiver at texel p: its kernel radius (sat's blocker search on the slab's SAT).
Receiver slab_receiver(int k, ivec2 p) {
    int search = search_radius(p);
    return receiver_from_search(slab_box_sum(k, p - search, p + search));
}

uint pack_texel(ivec2 p) { return uint(p.x) | uint(p.y) << 16; }
ivec2 unpack_texel(uint packed) { return ivec2(packed & 0xffffu, packed >> 16); }

const uint kPartialWork = 0u, kJointWork = 4u;
// Where record i of the list whose dispatch is at work[base] lies in `records`.
uint record_index(uint base, uint i) { return base == kPartialWork ? i : uint(map_size().x * map_size().y) + i; }
#endif
