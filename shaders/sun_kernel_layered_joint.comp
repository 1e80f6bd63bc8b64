#version 460
// layered, the kernel where slabs can overlap: V(x) = int S(d) prod_k T_k(x + t_k d) dd / int S.
//
// Each slab k first gets its own distance t_k, the sat method's: the opacity-weighted mean
// depth of the slab's casters over the receiver's blocker search (its own SAT), and its
// kernel's bounding box is tested in O(1) through that SAT: all T = 0 gives V = 0, all
// T = 1 (or a kernel under half a texel, whose V is the texel's own T) a factor. Where one
// slab is left partial, V is the factors times that slab's span kernel (sun_spans.glsl,
// exactly kernel.sat's V_k): prod_k V_k, exact there. Receivers with two or more partial
// slabs are integrated jointly: one jittered point in each cell of an n x n grid over the
// sun's 2 alpha square (unbiased; ~n^-1.5 error on an edge, also on the axis-aligned
// steps of a texel raster, where one shift shared by all cells errs ~1/n), each point
// weighted by the shape and reading every partial slab's transmittance at its own offset
// t_k d. Where the widest partial kernel spans fewer texels than n, the cells are that
// slab's texels instead: fewer points, and that slab's transmittance is exact per cell.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { JointPush pc; };
#include "sun_kernel.glsl" // binding 0 (sat) is slab 0's SAT
#define KOMOREBI_TILES_BINDING 21
#include "kernel_tiles.glsl" // the view's marks only: mixed or unseen

layout(local_size_x = 8, local_size_y = 8) in;

// Separate bindings rather than arrays: constant indices need no dynamic-indexing feature.
layout(set = 0, binding = 1, rgba32ui) uniform readonly uimage2D sat1;
layout(set = 0, binding = 2, rgba32ui) uniform readonly uimage2D sat2;
layout(set = 0, binding = 3, rgba32ui) uniform readonly uimage2D sat3;
layout(set = 0, binding = 4, rgba32ui) uniform readonly uimage2D sat4;
layout(set = 0, binding = 5, rgba32ui) uniform readonly uimage2D sat5;
layout(set = 0, binding = 6, rgba32ui) uniform readonly uimage2D sat6;
layout(set = 0, binding = 7, rgba32ui) uniform readonly uimage2D sat7;
// The slab maps (sun.layers): transmittance in .w.
layout(set = 0, binding = 8, rgba32f) uniform readonly image2D map0;
layout(set = 0, binding = 9, rgba32f) uniform readonly image2D map1;
layout(set = 0, binding = 10, rgba32f) uniform readonly image2D map2;
layout(set = 0, binding = 11, rgba32f) uniform readonly image2D map3;
layout(set = 0, binding = 12, rgba32f) uniform readonly image2D map4;
layout(set = 0, binding = 13, rgba32f) uniform readonly image2D map5;
layout(set = 0, binding = 14, rgba32f) uniform readonly image2D map6;
layout(set = 0, binding = 15, rgba32f) uniform readonly image2D map7;
// The sun's shape over its 2 alpha square, cells x cells, row 0 on the zenith side.
layout(set = 0, binding = 16, std430) readonly buffer Shape { float shape_cells[]; };
layout(set = 0, binding = 17, r32f) uniform writeonly image2D visibility;
// Bindings 18-20: the span tables (sun_spans.glsl); 21: the view's tile marks.
// Each slab's T row prefix sums (kernel.layered_rows.k), the span kernel's row taps.
layout(set = 0, binding = 22, std430) readonly buffer RowT0 { uint row_t0[]; };
layout(set = 0, binding = 23, std430) readonly buffer RowT1 { uint row_t1[]; };
layout(set = 0, binding = 24, std430) readonly buffer RowT2 { uint row_t2[]; };
layout(set = 0, binding = 25, std430) readonly buffer RowT3 { uint row_t3[]; };
layout(set = 0, binding = 26, std430) readonly buffer RowT4 { uint row_t4[]; };
layout(set = 0, binding = 27, std430) readonly buffer RowT5 { uint row_t5[]; };
layout(set = 0, binding = 28, std430) readonly buffer RowT6 { uint row_t6[]; };
layout(set = 0, binding = 29, std430) readonly buffer RowT7 { uint row_t7[]; };

const int kMaxSlabs = 8;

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

float slab_transmittance(int k, ivec2 p) {
    switch (k) {
    case 0: return imageLoad(map0, p).w;
    case 1: return imageLoad(map1, p).w;
    case 2: return imageLoad(map2, p).w;
    case 3: return imageLoad(map3, p).w;
    case 4: return imageLoad(map4, p).w;
    case 5: return imageLoad(map5, p).w;
    case 6: return imageLoad(map6, p).w;
    default: return imageLoad(map7, p).w;
    }
}

// box_sum of sun_kernel.glsl on slab k's SAT.
uvec4 slab_box_sum(int k, ivec2 lo, ivec2 hi) {
    lo = max(lo, ivec2(0));
    hi = min(hi, map_size() - 1);
    if (hi.x < lo.x || hi.y < lo.y) return uvec4(0);
    return slab_sat(k, hi) - slab_sat(k, ivec2(lo.x - 1, hi.y)) - slab_sat(k, ivec2(hi.x, lo.y - 1)) +
           slab_sat(k, lo - 1);
}

// Slab k's T summed over row y up to column x (x >= -1 and inside the map).
uint slab_row_prefix(int k, int x, int y) {
    if (x < 0) return 0u;
    int i = y * map_size().x + x;
    switch (k) {
    case 0: return row_t0[i];
    case 1: return row_t1[i];
    case 2: return row_t2[i];
    case 3: return row_t3[i];
    case 4: return row_t4[i];
    case 5: return row_t5[i];
    case 6: return row_t6[i];
    default: return row_t7[i];
    }
}

// The span kernel (sun_spans.glsl) on slab `spans_slab`: rows from its row prefix sums,
// strips from its SAT, the same integer sums as kernel.sat's.
int spans_slab = 0;
uint spans_row_sum(int x0, int x1, int y) {
    return slab_row_prefix(spans_slab, x1, y) - slab_row_prefix(spans_slab, x0 - 1, y);
}
uint spans_box_sum(int x0, int y0, int x1, int y1) { return slab_box_sum(spans_slab, ivec2(x0, y0), ivec2(x1, y1)).x; }
#define KOMOREBI_SPANS_BINDING 18
#include "sun_spans.glsl"

// The jitter of grid cell `cell` at receiver p, uniform in [0, 1)^2: pcg3d (Jarzynski and
// Olano 2020), an integer hash, so a still scene gives the same points every frame.
vec2 jitter(ivec2 p, int cell) {
    uvec3 v = uvec3(uvec2(p), uint(cell)) * 1664525u + 1013904223u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v ^= v >> 16u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    return vec2(v.xy >> 8u) / 16777216.0;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    if (tile_class() == kTileUnseen) return; // the view reads no texel of it: V stays unwritten
    int count = pc.slab_count;
    int search = search_radius(p);

    // Slabs uniform over their kernel's box (V_k 0 or 1) or hard (a kernel under half a
    // texel) are factors; the others are partial and go into the joint integral.
    float factor = 1.0;
    int partial[kMaxSlabs];
    float radius[kMaxSlabs];
    int n_partial = 0;
    for (int k = 0; k < count; ++k) {
        Receiver rc = receiver_from_search(slab_box_sum(k, p - search, p + search));
        if (rc.open || rc.radius < 0.5) {
            factor *= float(slab_box_sum(k, p, p).x) / kFixedOne;
            continue;
        }
        int reach = min(int(floor(rc.radius)), pc.table_radius - 1) + 1;
        ivec2 lo = p - reach, hi = p + reach;
        uint t_sum = slab_box_sum(k, lo, hi).x;
        if (t_sum == box_area(lo, hi) * 65535u) continue;
        if (t_sum == 0u) factor = 0.0;
        if (factor == 0.0) {
            imageStore(visibility, p, vec4(0.0));
            return;
        }
        partial[n_partial] = k;
        radius[n_partial] = rc.radius;
        ++n_partial;
    }
    if (n_partial < 2) { // prod V_k is exact here
        float v = factor;
        if (n_partial == 1) {
            spans_slab = partial[0];
            v *= blended_spans_visibility(p, radius[0]);
        }
        imageStore(visibility, p, vec4(v));
        return;
    }

    // The grid over the widest partial kernel, r_wide texels: n x n cells over [-r, r]^2, or
    // its (2 reach + 1)^2 texels when fewer.
    float r_wide = 0.0;
    for (int m = 0; m < n_partial; ++m) r_wide = max(r_wide, radius[m]);
    int reach = int(ceil(r_wide - 0.5));
    int n = pc.grid_n, cells = pc.shape_cells;
    float side = 2.0 * r_wide; // grid side in the wide slab's texels
    if (2 * reach + 1 < n) {
        n = 2 * reach + 1;
        side = float(n);
    }
    vec2 centre = vec2(p) + 0.5;
    float num = 0.0, den = 0.0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            // Over the shape's square, as brute's taps: uv = 1/2 + texel offset / (2 r).
            vec2 uv = 0.5 + ((vec2(i, j) + jitter(p, j * n + i)) / float(n) - 0.5) * side / (2.0 * r_wide);
            if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) continue;
            ivec2 cell = min(ivec2(uv * float(cells)), ivec2(cells - 1));
            float w = shape_cells[cell.y * cells + cell.x];
            if (w == 0.0) continue;
            vec2 offset = 2.0 * uv - 1.0; // in kernel radii: texel offset = offset * r_k
            float through = 1.0;
            bool inside = true;
            for (int m = 0; m < n_partial && through > 0.0; ++m) {
                ivec2 q = ivec2(floor(centre + offset * radius[m]));
                if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, map_size()))) {
                    inside = false; // normalised by the weight inside the map, as sat does
                    break;
                }
                through *= slab_transmittance(partial[m], q);
            }
            if (!inside) continue;
            num += w * through;
            den += w;
        }
    }
    imageStore(visibility, p, vec4(den > 0.0 ? factor * num / den : 0.0));
}
