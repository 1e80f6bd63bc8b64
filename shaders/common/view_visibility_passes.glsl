// The bindings and helpers of view_visibility's two passes (one binding list,
// view_visibility_pass.cpp): view_visibility.comp shades the sky and the ground and lists
// every other surface pixel; view_visibility_off_ground.comp runs over that list only.
// Two passes, not one with a branch: a CPU driver (lavapipe) runs every branch under a
// lane mask, so in one shader each ground pixel paid for the off-ground kernel too.
#ifndef KOMOREBI_VIEW_VISIBILITY_PASSES_GLSL
#define KOMOREBI_VIEW_VISIBILITY_PASSES_GLSL

#include "kernel_push.h"
#define KOMOREBI_CASCADE_SET 0
#define KOMOREBI_CASCADE_BINDING 1
#define KOMOREBI_CASCADE_SLAB_BINDING 8
#include "komorebi_cascades.glsl"
#include "view_depth.glsl"

layout(set = 0, binding = 0) uniform sampler2D view_depth; // nearest
// Bindings 1-5: the cascades (komorebi_cascades.glsl).
layout(set = 0, binding = 6, r16) uniform writeonly image2D mask;
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D positions;
// Bindings 8-15: level 0's height slabs (komorebi_cascades.glsl).
// The off-ground pixels: (groups, 1, 1, count), a VkDispatchIndirectCommand and the list's
// length (zeroed each frame), then the pixels, x | y << 16.
#ifdef KOMOREBI_VIEW_LIST_WRITE
#define KOMOREBI_VIEW_LIST_ACCESS
#else
#define KOMOREBI_VIEW_LIST_ACCESS readonly
#endif
layout(set = 0, binding = 16, std430) KOMOREBI_VIEW_LIST_ACCESS buffer OffGround {
    uint off_ground_work[4];
    uint off_ground_pixels[];
};
const uint kOffGroundGroup = 64u; // view_visibility_off_ground.comp's local size
// Its dispatch is capped at the work-group count every device allows (65535 along x); each
// invocation then takes every kOffGroundGroup * groups-th pixel from its own.
uint off_ground_groups(uint pixels) { return min((pixels + kOffGroundGroup - 1u) / kOffGroundGroup, 65535u); }

layout(push_constant) uniform PushBlock { ViewVisibilityPush pc; };

// The local position the pixel at integer coordinates q sees (clamped to the view), and
// whether it is a surface (not the sky).
vec3 position_at(ivec2 q, ivec2 size, out bool surface) {
    return komorebi_view_position(view_depth, pc.inverse_view_proj, pc.reversed_z, q, size, surface);
}

// From the camera toward the surface the pixel sees at p (its near-plane point to p).
vec3 view_ray(ivec2 pixel, ivec2 size, vec3 p) {
    return p - komorebi_unproject(pc.inverse_view_proj, pixel, size, pc.reversed_z == 1 ? 1.0 : 0.0);
}

#endif
