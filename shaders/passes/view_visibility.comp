#version 460
// Per-pixel sun visibility for whatever the camera sees, first pass: the host's depth buffer
// gives each pixel's position; the sky gets V = 1, the ground its cascade levels' V
// (komorebi_cascades.glsl: the finest level that holds it, fading into the next coarser
// one near a level's edge, so no seam shows), and every other surface pixel is listed for
// view_visibility_off_ground.comp. V is written before n.L and before the eclipse's
// dimming (Lighting::sun_scale), as engines consume a sun-shadow mask.
// docs/design.md#per-pixel-visibility.
#extension GL_GOOGLE_include_directive : require
#define KOMOREBI_VIEW_LIST_WRITE
#include "view_visibility_passes.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// The work group's listed pixels: counted in shared memory, then one atomic reserves their
// place in the list (one a pixel cost lavapipe far more).
shared uint group_count, group_base;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(mask);
    if (gl_LocalInvocationIndex == 0u) group_count = 0u;
    barrier();

    bool listed = false;
    uint slot = 0u;
    if (all(lessThan(pixel, size))) {
        bool surface;
        vec3 p = position_at(pixel, size, surface);
        if (!surface) { // nothing to shade: V = 1, no position
            imageStore(mask, pixel, vec4(1.0));
            if (pc.write_positions == 1) imageStore(positions, pixel, vec4(0.0));
        } else {
            // w: 1 + the level that serves the pixel and its blend (ViewFrame::positions).
            if (pc.write_positions == 1)
                imageStore(positions, pixel, vec4(p + pc.origin.xyz, 1.0 + komorebi_cascade_level(p, pc.levels)));
            // pc.origin.w >= 0: no light space this frame (the sun is down), every surface gets it.
            if (pc.origin.w >= 0.0)
                imageStore(mask, pixel, vec4(pc.origin.w));
            else if (komorebi_on_ground(p)) // seen from below, the plane itself is in the sun's way
                imageStore(mask, pixel,
                           vec4(pc.levels > 0 && view_ray(pixel, size, p).y > 0.0
                                    ? 0.0
                                    : komorebi_cascade_ground_visibility(p, pc.levels)));
            else {
                listed = true;
                slot = atomicAdd(group_count, 1u);
            }
        }
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u && group_count > 0u) {
        group_base = atomicAdd(off_ground_work[3], group_count);
        atomicMax(off_ground_work[0], off_ground_groups(group_base + group_count));
    }
    barrier();
    if (listed) off_ground_pixels[group_base + slot] = uint(pixel.x) | uint(pixel.y) << 16;
}
