#version 460
// Per-pixel sun visibility for whatever the camera sees: the host's depth buffer gives each
// pixel's position, and komorebi_cascades.glsl evaluates V there from the finest cascade
// level that holds it, fading into the next coarser level near a level's edge, so no seam
// shows. V is written before n.L and before the eclipse's dimming (Lighting::sun_scale), as
// engines consume a sun-shadow mask. docs/design.md#per-pixel-visibility.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
#define KOMOREBI_CASCADE_SET 0
#define KOMOREBI_CASCADE_BINDING 1
#include "komorebi_cascades.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D view_depth; // nearest
// Bindings 1-13: the cascades (komorebi_cascades.glsl).
layout(set = 0, binding = 14, r16) uniform writeonly image2D mask;
layout(set = 0, binding = 15, rgba32f) uniform writeonly image2D positions;

layout(push_constant) uniform PushBlock { ViewVisibilityPush pc; };

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(mask);
    if (any(greaterThanEqual(pixel, size))) return;
    float depth = texelFetch(view_depth, pixel, 0).r;
    bool sky = pc.reversed_z == 1 ? depth <= 0.0 : depth >= 1.0;
    if (sky) { // nothing to shade: V = 1, no position
        imageStore(mask, pixel, vec4(1.0));
        if (pc.write_positions == 1) imageStore(positions, pixel, vec4(0.0));
        return;
    }
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec4 h = pc.inverse_view_proj * vec4(ndc, depth, 1.0);
    vec3 p = h.xyz / h.w;
    // No light space this frame (the sun is down): every surface gets pc.origin.w.
    float v = pc.origin.w >= 0.0 ? pc.origin.w : komorebi_cascade_visibility(p, pc.levels, pc.tan_alpha, vec2(pixel));
    imageStore(mask, pixel, vec4(v));
    if (pc.write_positions == 1) imageStore(positions, pixel, vec4(p + pc.origin.xyz, 1.0));
}
