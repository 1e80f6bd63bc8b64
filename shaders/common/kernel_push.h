// The push constants of the compute shaders, one definition read by GLSL and by C++
// (engine/komorebi/src: `#include "kernel_push.h"` declares them in kmr::gpu), so a
// field's offset and meaning cannot drift between the two. Every struct holds only
// 4-byte scalars after the 16-byte LightSpaceGpu, padded to a multiple of 16 bytes: the
// push-constant block's std430 layout and the C++ layout are then the same bytes.
// A shader declares its block as
//   layout(push_constant) uniform PushBlock { ReceiverKernelPush pc; };
#ifndef KOMOREBI_KERNEL_PUSH_H
#define KOMOREBI_KERNEL_PUSH_H

#ifdef __cplusplus
#include "komorebi/gpu_types.hpp"

#include <cstdint>
namespace kmr::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#else
#include "light_space.glsl"
#endif

// sat_rows.comp: the map's depth range quantises depths.
struct RowSumsPush {
    LightSpaceGpu ls;
};

// The receiver search and the span tables: sun_kernel_brute, _sat and _tiles.comp.
struct ReceiverKernelPush {
    LightSpaceGpu ls;
    float tan_alpha;   // of the sun's angular radius
    float max_radius;  // kernel radii are clamped to this (texels): the span tables' reach
    int table_radius;  // radius the span tables were built for (sat's fractional blend)
    int tiles_on;      // 1: the tile classes of kernel.tiles are bound, 0: every tile is mixed
    int view_tiles_on; // kernel.tiles only: 1: the view's marks (view_tiles.comp) are bound
    int pad0;
    int pad1;
    int pad2;
};

// sun_kernel_separable_h and _v.comp.
struct SeparablePush {
    LightSpaceGpu ls;
    float tan_alpha;
    float max_radius;
    int cells; // n of the n x n rasterization the factors came from
    int rank;  // terms
};

// sun_kernel_layered_joint.comp: slab 0's SAT is the search's, the others its own.
struct JointPush {
    LightSpaceGpu ls;
    float tan_alpha;
    float max_radius;
    int table_radius;
    int slab_count;  // K
    int grid_n;      // n of the n x n quadrature grid over the sun's square
    int shape_cells; // side of the shape table the points are weighted with
    int tiles_on;    // 1: the view's tile marks are bound (kernel_tiles.glsl): unseen tiles stop
    int slab_stride; // uints from one slab's T row sums (and T SAT) to the next (layered_slabs.glsl)
};

// sun_kernel_layered_combine.comp.
struct CombinePush {
    int slab_count;
    int pad0;
    int pad1;
    int pad2;
};

// sun_kernel_pcss.comp: Poisson-disk blocker search and PCF.
struct PcssPush {
    LightSpaceGpu ls;
    float tan_alpha;
    float max_radius;
    float depth_bias; // metres along L: casters closer than this do not shadow
    float pad0;
    int blocker_taps;
    int pcf_taps;
    int blocker_first; // index of the blocker disk's first point in the tap buffer
    int pcf_first;     // index of the PCF disk's first point
};

// ground_map.comp: the ground rectangle relative to the local origin.
struct GroundMapPush {
    LightSpaceGpu ls;
    float x0;
    float z0;
    float x1;
    float z1;
    float sun_scale; // 0 below the horizon or under a full eclipse
    float pad0;
    float pad1;
    float pad2;
};

// view_visibility.comp: the host's depth buffer back to positions relative to the local
// origin, and what the per-pixel pass needs besides the levels (komorebi_cascades.glsl).
struct ViewVisibilityPush {
    mat4 inverse_view_proj; // clip (x, y, depth, 1) -> local position (homogeneous)
    vec4 origin;            // xyz: the local origin (world metres; positions are written in world metres);
                            // w: >= 0, V of every surface pixel (the sun is down), < 0 evaluate the levels
    float tan_alpha;
    int levels;          // cascade levels in the buffer, [0, 4]
    int reversed_z;      // 1: depth 0 is the far plane (sky), 1 the near one
    int write_positions; // 1: the positions image is bound and written
};

// view_tiles.comp: the same depth-to-position transform, and which levels' tiles to mark.
struct ViewTilesPush {
    mat4 inverse_view_proj;
    int levels;        // cascade levels in the buffer, [0, 4]
    int marked_levels; // bit k: level k's tiles are marked (its image is bound)
    int reversed_z;
    int clear; // 1: write kTileUnseen to every tile of the marked levels (one invocation per tile)
};

#ifdef __cplusplus
static_assert(sizeof(GroundMapPush) == 96 && sizeof(ViewVisibilityPush) == 96 && sizeof(ViewTilesPush) == 80);
static_assert(sizeof(RowSumsPush) == 64 && sizeof(ReceiverKernelPush) == 96 && sizeof(SeparablePush) == 80 &&
              sizeof(JointPush) == 96 && sizeof(CombinePush) == 16 && sizeof(PcssPush) == 96);
} // namespace kmr::gpu
#endif

#endif
