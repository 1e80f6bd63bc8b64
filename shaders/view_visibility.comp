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
#define KOMOREBI_CASCADE_SLAB_BINDING 16
#include "komorebi_cascades.glsl"
#include "view_depth.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D view_depth; // nearest
// Bindings 1-13: the cascades (komorebi_cascades.glsl).
layout(set = 0, binding = 14, r16) uniform writeonly image2D mask;
layout(set = 0, binding = 15, rgba32f) uniform writeonly image2D positions;
// Bindings 16-23: level 0's height slabs (komorebi_cascades.glsl).

layout(push_constant) uniform PushBlock { ViewVisibilityPush pc; };

// The local position the pixel at integer coordinates q sees (clamped to the view), and
// whether it is a surface (not the sky).
vec3 position_at(ivec2 q, ivec2 size, out bool surface) {
    return komorebi_view_position(view_depth, pc.inverse_view_proj, pc.reversed_z, q, size, surface);
}

// The surface's normal from the depth buffer: along each axis the neighbour nearer in
// position (so an edge takes the side of the surface the pixel is on). Where both
// neighbours of an axis are sky the surface is taken as facing the sun (no plane offset).
vec3 normal_at(ivec2 pixel, ivec2 size, vec3 p) {
    bool s0, s1;
    vec3 axes[2];
    for (int a = 0; a < 2; ++a) {
        ivec2 step = a == 0 ? ivec2(1, 0) : ivec2(0, 1);
        vec3 forward = position_at(pixel + step, size, s0) - p;
        vec3 back = p - position_at(pixel - step, size, s1);
        if (!s0 && !s1) return vec3(0.0);
        axes[a] = !s1 || (s0 && dot(forward, forward) < dot(back, back)) ? forward : back;
    }
    vec3 n = cross(axes[0], axes[1]);
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}

// From the camera toward the surface the pixel sees at p (its near-plane point to p).
vec3 view_ray(ivec2 pixel, ivec2 size, vec3 p) {
    return p - komorebi_unproject(pc.inverse_view_proj, pixel, size, pc.reversed_z == 1 ? 1.0 : 0.0);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(mask);
    if (any(greaterThanEqual(pixel, size))) return;
    if (!komorebi_is_surface(texelFetch(view_depth, pixel, 0).r, pc.reversed_z)) { // nothing to shade: V = 1, no position
        imageStore(mask, pixel, vec4(1.0));
        if (pc.write_positions == 1) imageStore(positions, pixel, vec4(0.0));
        return;
    }
    bool surface;
    vec3 p = position_at(pixel, size, surface);
    float v = pc.origin.w; // >= 0: no light space this frame (the sun is down), every surface gets it
    if (v < 0.0) {
        // Ground pixels need no normal (they read their level's V); others find their plane.
        vec3 n = abs(p.y) <= kKomorebiGroundTolerance ? vec3(0, 1, 0) : normal_at(pixel, size, p);
        // The side the camera sees of a surface facing away from the sun gets no direct
        // light: the surface itself is in the way (a trunk's shaded side, a leaf's
        // underside). Its neighbours in the sun map cannot tell it from the sunlit side a
        // texel away, so it is decided here, by the normal turned toward the camera.
        if (dot(n, view_ray(pixel, size, p)) > 0.0) n = -n;
        v = pc.levels > 0 && dot(n, komorebi_level[0].ls.L_texel.xyz) < 0.0
                ? 0.0
                : komorebi_cascade_visibility(p, n, pc.levels, pc.tan_alpha, vec2(pixel));
    }
    imageStore(mask, pixel, vec4(v));
    if (pc.write_positions == 1) imageStore(positions, pixel, vec4(p + pc.origin.xyz, 1.0));
}
