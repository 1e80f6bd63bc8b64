#version 460
// layered where two or more slabs are partial over a receiver's kernel (listed by
// kernel.layered_classify): their gaps can line up (the product of their V_k is too dark)
// or be offset (too bright), so V = factor * int S(d) prod_k T_k(x + t_k d) dd / int S
// over the partial slabs, integrated directly: one jittered point in each cell of an
// n x n grid over the sun's 2 alpha square (unbiased; ~n^-1.5 error on an edge, also on the
// axis-aligned steps of a texel raster, where one shift shared by all cells errs ~1/n),
// each point weighted by the shape and reading every partial slab's transmittance at its
// own offset t_k d. Where the widest partial kernel spans fewer texels than n, the cells
// are that slab's texels instead: fewer points, and that slab's transmittance is exact per
// cell.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { JointPush pc; };
#include "sun_kernel.glsl"
#include "layered_slabs.glsl"

layout(local_size_x = 64) in;

// The jitter of grid cell `cell` at receiver p (the texel's world_texel, so the points stay
// with the world as a view level's window moves), uniform in [0, 1)^2: pcg3d (Jarzynski and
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

// V at the texel of record `index`.
void evaluate(uint index) {
    uvec4 record = records[record_index(kJointWork, index)];
    ivec2 p = unpack_texel(record.x);
    float factor = uintBitsToFloat(record.y);
    int n_partial = int(record.w);

    // Each partial slab's radius again (4 SAT reads: cheaper than carrying 8 floats).
    int partial[kMaxSlabs];
    float radius[kMaxSlabs];
    float r_wide = 0.0;
    for (int m = 0; m < n_partial; ++m) {
        partial[m] = int((record.z >> (3 * m)) & 7u);
        radius[m] = slab_receiver(partial[m], p).radius;
        r_wide = max(r_wide, radius[m]);
    }

    // The grid over the widest partial kernel, r_wide texels: n x n cells over [-r, r]^2, or
    // its (2 reach + 1)^2 texels when fewer.
    int reach = int(ceil(r_wide - 0.5));
    int n = pc.grid_n, cells = pc.shape_cells;
    float side = 2.0 * r_wide; // grid side in the wide slab's texels
    if (2 * reach + 1 < n) {
        n = 2 * reach + 1;
        side = float(n);
    }
    vec2 centre = vec2(p) + 0.5;
    ivec2 world_p = world_texel(pc.ls, p);
    float num = 0.0, den = 0.0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            // Over the shape's square, as brute's taps: uv = 1/2 + texel offset / (2 r).
            vec2 uv = 0.5 + ((vec2(i, j) + jitter(world_p, j * n + i)) / float(n) - 0.5) * side / (2.0 * r_wide);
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

void main() {
    uint stride = gl_NumWorkGroups.x * kListGroup;
    for (uint i = gl_GlobalInvocationID.x; i < work[kJointWork + 3u]; i += stride)
        evaluate(i);
}
