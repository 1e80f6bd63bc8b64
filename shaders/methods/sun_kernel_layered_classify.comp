#version 460
// layered, first of the kernel passes where slabs can overlap (common/layered_slabs.glsl):
// V(x) = int S(d) prod_k T_k(x + t_k d) dd / int S.
//
// Each slab k gets its own distance t_k, the sat method's: the opacity-weighted mean depth
// of the slab's casters over the receiver's blocker search (its own SAT), and its kernel's
// bounding box is tested in O(1) through that SAT: all T = 0 gives V = 0, all T = 1 (or a
// kernel under half a texel, whose V is the texel's own T) a factor. With no slab left
// partial V is written here; with one, the texel goes to kernel.layered_partial (the
// factors times that slab's span kernel: exact); with two or more, to kernel.layered_joint.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { JointPush pc; };
#include "sun_kernel.glsl" // binding 0 (sat) is slab 0's SAT
#define KOMOREBI_LAYERED_LISTS_WRITE
#include "layered_slabs.glsl"
#define KOMOREBI_TILES_BINDING 13
#include "kernel_tiles.glsl" // the view's marks only: mixed or unseen

layout(local_size_x = 8, local_size_y = 8) in;

// Each work group counts its own records in shared memory and reserves its lists' space
// with one atomic a list: a global atomic per texel cost lavapipe ~0.15 s a frame.
shared uint group_count[2], group_base[2];

// Slab k's classification at receiver p: `factor` takes the uniform and hard slabs; the
// partial ones are returned packed 3 bits each (their count in n_partial).
uint classify(ivec2 p, inout float factor, out int n_partial, out float first_radius) {
    int search = search_radius(p);
    uint partial_slabs = 0u;
    n_partial = 0;
    first_radius = 0.0;
    for (int k = 0; k < pc.slab_count && factor > 0.0; ++k) {
        Receiver rc = receiver_from_search(slab_box_sum(k, p - search, p + search));
        if (rc.open || rc.radius < 0.5) {
            factor *= float(slab_t(k, p)) / kFixedOne;
            continue;
        }
        int reach = min(int(floor(rc.radius)), pc.table_radius - 1) + 1;
        ivec2 lo = p - reach, hi = p + reach;
        uint t_sum = slab_t_box_sum(k, lo, hi);
        if (t_sum == box_area(lo, hi) * 65535u) continue;
        if (t_sum == 0u) factor = 0.0;
        if (n_partial == 0) first_radius = rc.radius;
        partial_slabs |= uint(k) << (3 * n_partial);
        ++n_partial;
    }
    return partial_slabs;
}

void main() {
    // The whole work group stays to the barriers; a tile no pixel reads leaves together.
    if (tile_class() == kTileUnseen) return; // the view reads no texel of it: V stays unwritten
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(p, map_size()));
    if (gl_LocalInvocationIndex == 0u) group_count[0] = group_count[1] = 0u;
    barrier();

    float factor = 1.0, first_radius = 0.0;
    int n_partial = 0;
    uint partial_slabs = inside ? classify(p, factor, n_partial, first_radius) : 0u;
    // The list this texel goes to (0: one partial slab, 1: more), or none: V is the factor.
    int list = !inside || factor == 0.0 || n_partial == 0 ? -1 : n_partial == 1 ? 0 : 1;
    if (inside && list < 0) imageStore(visibility, p, vec4(factor));
    uint slot = list >= 0 ? atomicAdd(group_count[list], 1u) : 0u;
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        for (int l = 0; l < 2; ++l) {
            uint base = l == 0 ? kPartialWork : kJointWork;
            group_base[l] = group_count[l] > 0u ? atomicAdd(work[base + 3u], group_count[l]) : 0u;
            // The list's dispatch covers every record reserved so far.
            if (group_count[l] > 0u) atomicMax(work[base], list_groups(group_base[l] + group_count[l]));
        }
    }
    barrier();
    if (list == 0)
        records[record_index(kPartialWork, group_base[0] + slot)] =
            uvec4(pack_texel(p), partial_slabs & 7u, floatBitsToUint(first_radius), floatBitsToUint(factor));
    else if (list == 1)
        records[record_index(kJointWork, group_base[1] + slot)] =
            uvec4(pack_texel(p), floatBitsToUint(factor), partial_slabs, uint(n_partial));
}
