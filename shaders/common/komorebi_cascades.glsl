// Per-position sun visibility from the view's cascade levels, for any shader: the function
// shaders/passes/view_visibility.comp runs at every pixel of the host's depth buffer, and a forward
// shader can run at a fragment's position. #include "komorebi_cascades.glsl" (installed with
// light_space.glsl and komorebi/limits.h) after defining where its 5 bindings start:
//
//   #define KOMOREBI_CASCADE_SET 0      // descriptor set
//   #define KOMOREBI_CASCADE_BINDING 1  // first binding:
//     +0       readonly storage buffer of CascadeLevelGpu (ViewFrame::levels_buffer(): the
//              levels finest first, then the far field's entry)
//     +1  sampler2D[KOMOREBI_MAX_LEVELS]: each level's V (ViewFrame::levels[k].visibility), bilinear
//     +2  sampler2D[KOMOREBI_MAX_LEVELS]: each level's sun map (levels[k].sun_map), nearest
//     +3  sampler2D[KOMOREBI_MAX_LEVELS]: each level's nearest depths (levels[k].nearest), nearest
//     +4  sampler2D: the far field (ViewFrame::far.visibility), bilinear
//   all clamped to edge. Bind any image for levels that are not there and for an inactive far
//   field (they are not read).
//   Optionally #define KOMOREBI_CASCADE_SLAB_BINDING too, where 8 more bindings start: level
//   0's height slab maps (ViewFrame::levels[0].slab_maps, nearest, clamp to edge; any image
//   past their count). Off-ground receivers in level 0 then give each slab above them its
//   own distance; without them they take one distance for the whole canopy.
//
// Then komorebi_cascade_visibility(local_position, normal, levels, tan_alpha, pixel) gives V in
// [0, 1] before n.L (multiply the sun's irradiance by V * sun_scale * max(0, dot(n, L))).
// Ground receivers (y = 0) read their level's V; any other receiver finds its own distance
// to the casters above it (a blocker search, then a disk of taps of radius t tan(alpha), the
// level's taps: CascadeLevelGpu::off_ground; hard: no search, no disk), so no receiver
// shades itself; with the slab bindings, one distance per height slab above it.
// A surface facing away from the sun is the caller's to darken (n.L <= 0: the surface itself
// is in the way; view_visibility.comp writes V = 0 there). docs/design.md#per-pixel-visibility.
#ifndef KOMOREBI_CASCADES_GLSL
#define KOMOREBI_CASCADES_GLSL

// Split by concern: the bindings, the levels' blend, one map's off-ground kernel, level 0's
// slabs; this file holds the entry points.
#include "cascade_bindings.glsl"
#include "cascade_blend.glsl"
#include "off_ground_visibility.glsl"
#include "slab_visibility.glsl"

#if KOMOREBI_MAX_LEVELS != 4
#error "the selections by level below name 4 levels (constant indices: no dynamic-indexing feature)"
#endif

// Metres within which a position counts as lying on the ground plane.
const float kKomorebiGroundTolerance = 2e-3;

// V of an off-ground receiver from level lv's sun map and nearest depths.
float komorebi_level_visibility(CascadeLevelGpu lv, sampler2D sun_map, sampler2D nearest, vec3 n, vec3 l,
                                float tan_alpha, float rotation) {
    if (lv.uniform_visibility >= 0.0) return lv.uniform_visibility;
    return komorebi_off_ground_visibility(lv.ls, sun_map, nearest, l, n, tan_alpha, rotation, int(lv.off_ground.x),
                                          int(lv.off_ground.y));
}

// Whether the position `p` (relative to the local origin) lies on the ground plane, where
// its level's V is the answer.
bool komorebi_on_ground(vec3 p) { return abs(p.y) <= kKomorebiGroundTolerance; }

// Past the last of `levels` levels: the far field's mean canopy transmittance at p, fading
// to 1 (no caster known) over its blend band at its window's edge; 1 where there is none.
float komorebi_far_visibility(vec3 p, int levels) {
    CascadeLevelGpu lv = komorebi_level[levels];
    if (lv.uniform_visibility >= 0.0) return lv.uniform_visibility;
    vec3 l = to_light(lv.ls, p);
    float w = komorebi_level_weight(lv, l);
    if (w <= 0.0) return 1.0;
    vec2 uv = light_to_texel(lv.ls, l.xy) / lv.ls.map.xy;
    return mix(1.0, textureLod(komorebi_far_field, uv, 0.0).r, w);
}

// V at a ground position p from the first `levels` levels: each level's V, bilinear, the
// finest first, each taking its weight of what the finer ones left; past the last level the
// far field's mean transmittance. Every method, the joint integral and the reference
// included, has already evaluated there.
float komorebi_cascade_ground_visibility(vec3 p, int levels) {
    float v = 0.0, left = 1.0;
    for (int k = 0; k < levels && left > 0.0; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        vec3 l = to_light(lv.ls, p);
        float w = komorebi_take_share(lv, p, l, left);
        if (w <= 0.0) continue;
        vec2 uv = light_to_texel(lv.ls, l.xy) / lv.ls.map.xy;
        float vk = lv.uniform_visibility >= 0.0 ? lv.uniform_visibility
                   : k == 0                     ? textureLod(komorebi_visibility[0], uv, 0.0).r
                   : k == 1                     ? textureLod(komorebi_visibility[1], uv, 0.0).r
                   : k == 2                     ? textureLod(komorebi_visibility[2], uv, 0.0).r
                                                : textureLod(komorebi_visibility[3], uv, 0.0).r;
        v += w * vk;
    }
    return left > 0.0 ? v + left * komorebi_far_visibility(p, levels) : v;
}

// Which level serves the position p, for debugging and tests: k + the share the levels
// after k take, where k is the finest level that holds p at all (1.25: level 1 with a
// quarter from level 2 or the far field); `levels` where none does (the far field alone).
float komorebi_cascade_level(vec3 p, int levels) {
    float left = 1.0;
    for (int k = 0; k < levels; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        float w = komorebi_take_share(lv, p, to_light(lv.ls, p), left);
        if (w > 0.0) return float(k) + left;
    }
    return float(levels);
}

// V at an off-ground position p on a surface of unit normal n (either side; the geometric
// normal: it places the receiver's plane): its own distance to the casters above it in the
// finest level that holds it (level 0's height slabs where bound), blended as the ground's.
// `pixel` turns the tap pattern.
float komorebi_cascade_off_ground_visibility(vec3 p, vec3 n, int levels, float tan_alpha, vec2 pixel) {
    float v = 0.0, left = 1.0;
    // Interleaved gradient noise turns each pixel's tap pattern (deterministic).
    float rotation = 6.2831853 * fract(52.9829189 * fract(dot(floor(pixel) + 0.5, vec2(0.06711056, 0.00583715))));
    int first = 0;
#ifdef KOMOREBI_CASCADE_SLAB_BINDING
    // Level 0's height slabs: its share here, outside the levels' loop (inside it, lavapipe
    // ran the whole shader ~2x slower even where no pixel took it).
    if (levels > 0 && komorebi_level[0].slabs.z > 0.0 && komorebi_level[0].uniform_visibility < 0.0) {
        CascadeLevelGpu lv = komorebi_level[0];
        vec3 l = to_light(lv.ls, p);
        float w = komorebi_take_share(lv, p, l, left);
        if (w > 0.0) v += w * komorebi_slab_visibility(lv.ls, lv.slabs, l, p.y, n, tan_alpha, rotation);
        first = 1;
    }
#endif
    for (int k = first; k < levels && left > 0.0; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        vec3 l = to_light(lv.ls, p);
        float w = komorebi_take_share(lv, p, l, left);
        if (w <= 0.0) continue;
        // Constant indices (no dynamic-indexing feature needed).
        float vk = k == 0   ? komorebi_level_visibility(lv, komorebi_sun_map[0], komorebi_nearest[0], n, l, tan_alpha, rotation)
                   : k == 1 ? komorebi_level_visibility(lv, komorebi_sun_map[1], komorebi_nearest[1], n, l, tan_alpha, rotation)
                   : k == 2 ? komorebi_level_visibility(lv, komorebi_sun_map[2], komorebi_nearest[2], n, l, tan_alpha, rotation)
                            : komorebi_level_visibility(lv, komorebi_sun_map[3], komorebi_nearest[3], n, l, tan_alpha, rotation);
        v += w * vk;
    }
    // Past the levels, the far field's ground statistic: far receivers off the ground (a
    // trunk 200 m away) are lit as the ground below them.
    return left > 0.0 ? v + left * komorebi_far_visibility(p, levels) : v;
}

// V at `p` (relative to the module's local origin) on a surface of unit normal `n` (either
// side) from the first `levels` levels; `tan_alpha` is the sun's angular radius's tangent
// (ViewFrame::tan_alpha), `pixel` the screen pixel (gl_FragCoord.xy in a fragment shader),
// which turns the tap pattern. The one call for a forward shader; view_visibility runs the
// two halves as passes of their own (a CPU driver runs a branch it skips under a lane mask,
// so ground pixels paid for the off-ground kernel: docs/design.md#per-pixel-visibility).
float komorebi_cascade_visibility(vec3 p, vec3 n, int levels, float tan_alpha, vec2 pixel) {
    return komorebi_on_ground(p) ? komorebi_cascade_ground_visibility(p, levels)
                                 : komorebi_cascade_off_ground_visibility(p, n, levels, tan_alpha, pixel);
}


#endif
