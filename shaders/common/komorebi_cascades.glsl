// Per-position sun visibility from the view's cascade levels, for any shader: the function
// shaders/view_visibility.comp runs at every pixel of the host's depth buffer, and a forward
// shader can run at a fragment's position. #include "komorebi_cascades.glsl" (installed with
// light_space.glsl) after defining where its 13 bindings start:
//
//   #define KOMOREBI_CASCADE_SET 0      // descriptor set
//   #define KOMOREBI_CASCADE_BINDING 1  // first binding:
//     +0       readonly storage buffer of CascadeLevelGpu (ViewFrame::shader_levels, finest first)
//     +1..+4   each level's V (ViewFrame::levels[k].visibility), bilinear, clamp to edge
//     +5..+8   each level's sun map (levels[k].sun_map), nearest, clamp to edge
//     +9..+12  each level's nearest depths (levels[k].nearest), nearest, clamp to edge
//   Bind any image for levels that are not there (they are not read).
//   Optionally #define KOMOREBI_CASCADE_SLAB_BINDING too, where 8 more bindings start: level
//   0's height slab maps (ViewFrame::levels[0].slab_maps, nearest, clamp to edge; any image
//   past their count). Off-ground receivers in level 0 then give each slab above them its
//   own distance; without them they take one distance for the whole canopy.
//
// Then komorebi_cascade_visibility(local_position, normal, levels, tan_alpha, pixel) gives V in
// [0, 1] before n.L (multiply the sun's irradiance by V * sun_scale * max(0, dot(n, L))).
// Ground receivers (y = 0) read their level's V; any other receiver finds its own distance
// to the casters above it (a blocker search, then a disk of taps of radius t tan(alpha)), so
// no receiver shades itself; with the slab bindings, one distance per height slab above it.
// A surface facing away from the sun is the caller's to darken (n.L <= 0: the surface itself
// is in the way; view_visibility.comp writes V = 0 there). docs/design.md#per-pixel-visibility.
#ifndef KOMOREBI_CASCADES_GLSL
#define KOMOREBI_CASCADES_GLSL

#include "komorebi/limits.h"
#include "light_space.glsl"

#ifndef KOMOREBI_CASCADE_SET
#define KOMOREBI_CASCADE_SET 0
#endif
#ifndef KOMOREBI_CASCADE_BINDING
#error "define KOMOREBI_CASCADE_BINDING, the first of the cascades' 13 bindings"
#endif

// One cascade level (kmr::CascadeLevelGpu, 96 bytes).
struct CascadeLevelGpu {
    LightSpaceGpu ls;
    float margin;             // texels at the map's edge whose V is not valid (the kernels' reach)
    float blend;              // texels over which a level fades into the next coarser one
    float uniform_visibility; // >= 0: the level was skipped and V is this everywhere in it
    float pad0;
    vec4 slabs; // level 0's height slabs: lowest caster height, slabs per metre, count (0: none)
};

layout(std430, set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING) readonly buffer KomorebiLevels {
    CascadeLevelGpu komorebi_level[];
};
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 1) uniform sampler2D komorebi_visibility0;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 2) uniform sampler2D komorebi_visibility1;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 3) uniform sampler2D komorebi_visibility2;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 4) uniform sampler2D komorebi_visibility3;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 5) uniform sampler2D komorebi_sun_map0;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 6) uniform sampler2D komorebi_sun_map1;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 7) uniform sampler2D komorebi_sun_map2;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 8) uniform sampler2D komorebi_sun_map3;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 9) uniform sampler2D komorebi_nearest0;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 10) uniform sampler2D komorebi_nearest1;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 11) uniform sampler2D komorebi_nearest2;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 12) uniform sampler2D komorebi_nearest3;

#ifdef KOMOREBI_CASCADE_SLAB_BINDING
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 0) uniform sampler2D komorebi_slab0;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 1) uniform sampler2D komorebi_slab1;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 2) uniform sampler2D komorebi_slab2;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 3) uniform sampler2D komorebi_slab3;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 4) uniform sampler2D komorebi_slab4;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 5) uniform sampler2D komorebi_slab5;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 6) uniform sampler2D komorebi_slab6;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 7) uniform sampler2D komorebi_slab7;
#endif

// Metres within which a position counts as lying on the ground plane.
const float kKomorebiGroundTolerance = 2e-3;
const int kKomorebiSearchTaps = 16;
const int kKomorebiKernelTaps = 64;

// Points of a Vogel (golden-angle) spiral filling the unit disk evenly.
vec2 komorebi_vogel(int i, int n, float rotation) {
    float r = sqrt((float(i) + 0.5) / float(n));
    float theta = float(i) * 2.39996323 + rotation;
    return r * vec2(cos(theta), sin(theta));
}

// The texel under continuous texel coordinates t, clamped to the map (nearest filtering
// through texelFetch: on a CPU driver a sampler's filtering costs several times more).
ivec2 komorebi_texel_at(vec2 t, vec2 size) { return clamp(ivec2(floor(t)), ivec2(0), ivec2(size) - 1); }

// The receiver's plane in the sun map: its depth along L at a lateral offset of one texel in
// x and in y (texel coordinates; rows grow along -U). A caster counts as above the receiver
// only where it lies above this plane, so a wall or a slope facing the sun does not shade
// itself at the taps beside it. |n.L| is held at 0.2 or more: a surface almost parallel to
// the sun's rays gets little light anyway, and its plane would leave every tap below it.
vec2 komorebi_plane_gradient(LightSpaceGpu ls, vec3 n) {
    float nl = dot(n, ls.L_texel.xyz);
    nl = nl < 0.0 ? min(nl, -0.2) : max(nl, 0.2);
    return -vec2(dot(n, ls.R_a0.xyz), -dot(n, ls.U_b0.xyz)) * ls.L_texel.w / nl;
}

// Transmittance toward the sun at continuous texel coordinates t for a receiver whose plane
// lies at depth d_above (its depth plus the bias) at `centre` and slopes by `gradient` per
// texel: each of the four texels around t blocks only where a caster lies above that plane,
// and the four blend bilinearly. Nearest texels would quantize a kernel of a few texels to
// whole texels and make V step as the receiver moves.
float komorebi_transmittance_above(sampler2D sun_map, sampler2D nearest, vec2 t, vec2 size, vec2 centre,
                                   float d_above, vec2 gradient) {
    vec2 f = t - 0.5;
    vec2 corner = floor(f);
    vec2 w = f - corner;
    vec2 uv = (corner + 1.0) / size; // the corner the four texels share
    vec4 n = textureGather(nearest, uv, 0);
    vec4 T = textureGather(sun_map, uv, 3);
    // Gather order: (i0, j1), (i1, j1), (i1, j0), (i0, j0); texel centres at corner + 0.5.
    vec2 c = corner + 0.5 - centre;
    vec4 plane = d_above + vec4(dot(gradient, c + vec2(0, 1)), dot(gradient, c + vec2(1, 1)),
                                dot(gradient, c + vec2(1, 0)), dot(gradient, c));
    vec4 v = mix(vec4(1.0), T, greaterThan(n, plane));
    return mix(mix(v.w, v.z, w.x), mix(v.x, v.y, w.x), w.y);
}

// V of a receiver off the ground at light coordinates l (lateral a, b and depth d) with
// unit normal n (either side).
float komorebi_off_ground_visibility(LightSpaceGpu ls, sampler2D sun_map, sampler2D nearest, vec3 l, vec3 normal,
                                     float tan_alpha, float rotation) {
    vec2 centre = light_to_texel(ls, l.xy);
    vec2 size = ls.map.xy;
    float d = l.z - ls.map.z;
    float texel = ls.L_texel.w;
    float bias = 1.5 * texel + 0.01; // metres along L: the receiver's own surface
    vec2 gradient = komorebi_plane_gradient(ls, normal);
    float search = clamp((ls.map.w - d) * tan_alpha / texel, 1.0, float(KOMOREBI_MAX_KERNEL_RADIUS));

    float blockers = 0.0, depth_sum = 0.0;
    for (int i = 0; i < kKomorebiSearchTaps; ++i) {
        ivec2 tap = komorebi_texel_at(centre + komorebi_vogel(i, kKomorebiSearchTaps, rotation) * search, size);
        float d_tap = d + dot(gradient, vec2(tap) + 0.5 - centre); // the receiver's plane there
        vec2 extremes = texelFetch(nearest, tap, 0).rg;
        if (extremes.x <= d_tap + bias) continue; // nothing above the receiver on this ray
        vec4 sums = texelFetch(sun_map, tap, 0);
        // The opacity-weighted mean counts every caster on the ray. Use it when every caster
        // lies above the receiver; when the lowest is the receiver's own surface, take one
        // opaque layer at its depth out; when casters lie below the receiver too, the mean
        // cannot be split, and the nearest caster's depth stands in (exact for one layer,
        // too far for a deep canopy).
        float lowest = -extremes.y;
        float mean = sums.y > 0.0 ? sums.x / sums.y : extremes.x;
        if (abs(lowest - d_tap) <= bias && sums.y > 1.0)
            mean = (sums.x - lowest) / (sums.y - 1.0);
        else if (lowest < d_tap - bias)
            mean = extremes.x;
        depth_sum += mean > d_tap + bias ? mean : extremes.x;
        blockers += 1.0;
    }
    if (blockers == 0.0) return 1.0;
    float t = depth_sum / blockers - d;
    float radius = t * tan_alpha / texel;
    if (radius < 0.5) return komorebi_transmittance_above(sun_map, nearest, centre, size, centre, d + bias, gradient);
    float sum = 0.0;
    for (int i = 0; i < kKomorebiKernelTaps; ++i)
        sum += komorebi_transmittance_above(sun_map, nearest,
                                            centre + komorebi_vogel(i, kKomorebiKernelTaps, rotation) * radius, size,
                                            centre, d + bias, gradient);
    return sum / float(kKomorebiKernelTaps);
}

#ifdef KOMOREBI_CASCADE_SLAB_BINDING
const int kKomorebiMaxSlabs = 8;

// Slab k's (sum opacity * depth, sum opacity, 0, T) at texel q.
vec4 komorebi_slab_texel(int k, ivec2 q) {
    switch (k) {
    case 0: return texelFetch(komorebi_slab0, q, 0);
    case 1: return texelFetch(komorebi_slab1, q, 0);
    case 2: return texelFetch(komorebi_slab2, q, 0);
    case 3: return texelFetch(komorebi_slab3, q, 0);
    case 4: return texelFetch(komorebi_slab4, q, 0);
    case 5: return texelFetch(komorebi_slab5, q, 0);
    case 6: return texelFetch(komorebi_slab6, q, 0);
    default: return texelFetch(komorebi_slab7, q, 0);
    }
}

// Slab k's casters at texel q that lie above the receiver's plane (depth `plane` there,
// plus the bias): (their mean depth, their transmittance), or (-1, 1) where there are none.
// The receiver's own surface lies on the plane and so counts as none.
vec2 komorebi_slab_above(int k, ivec2 q, float plane, float bias) {
    vec4 t = komorebi_slab_texel(k, q);
    if (t.y <= 0.0 || t.x <= (plane + bias) * t.y) return vec2(-1.0, 1.0);
    return vec2(t.x / t.y, t.w);
}

// Slab k's transmittance above the receiver's plane at continuous texel coordinates t:
// the four texels around t blend bilinearly (as komorebi_transmittance_above).
float komorebi_slab_transmittance_above(int k, vec2 t, vec2 size, vec2 centre, float d, vec2 gradient,
                                        float bias) {
    vec2 f = t - 0.5;
    vec2 corner = floor(f);
    vec2 w = f - corner;
    float v[4];
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 q = clamp(ivec2(corner) + o, ivec2(0), ivec2(size) - 1);
        v[i] = komorebi_slab_above(k, q, d + dot(gradient, corner + vec2(o) + 0.5 - centre), bias).y;
    }
    return mix(mix(v[0], v[1], w.x), mix(v[2], v[3], w.x), w.y);
}

// V of an off-ground receiver at height `height` from level 0's height slabs: slabs below
// the receiver's own cannot shade it (a ray toward the sun only rises); each slab from its
// own up finds its distance t_k with a blocker search over its own map, and every tap of
// the kernel reads each slab at its own offset t_k tan(alpha) d, the product of their
// transmittances (layered's joint integral, per position). A canopy metres deep then
// gives near leaves small images and far ones large, where one distance gives all the
// same size.
float komorebi_slab_visibility(LightSpaceGpu ls, vec4 slabs, vec3 l, float height, vec3 normal, float tan_alpha,
                               float rotation) {
    vec2 centre = light_to_texel(ls, l.xy);
    vec2 size = ls.map.xy;
    float d = l.z - ls.map.z;
    float texel = ls.L_texel.w;
    float bias = 1.5 * texel + 0.01; // as komorebi_off_ground_visibility
    vec2 gradient = komorebi_plane_gradient(ls, normal);
    float search = clamp((ls.map.w - d) * tan_alpha / texel, 1.0, float(KOMOREBI_MAX_KERNEL_RADIUS));
    int count = int(slabs.z);
    int own = clamp(int(floor((height - slabs.x) * slabs.y)), 0, count - 1);

    int slab[kKomorebiMaxSlabs];
    float radius[kKomorebiMaxSlabs];
    int n = 0;
    for (int k = own; k < count; ++k) {
        // The slab's casters lie at most (its top - height) / sin e along the rays: no
        // farther out can one of them be in the receiver's kernel.
        float top = slabs.x + float(k + 1) / slabs.y;
        float reach = clamp((top - height) / max(ls.L_texel.y, 1e-3) * tan_alpha / texel, 1.0, search);
        float blockers = 0.0, depth_sum = 0.0;
        for (int i = 0; i < kKomorebiSearchTaps; ++i) {
            ivec2 tap = komorebi_texel_at(centre + komorebi_vogel(i, kKomorebiSearchTaps, rotation) * reach, size);
            vec2 above = komorebi_slab_above(k, tap, d + dot(gradient, vec2(tap) + 0.5 - centre), bias);
            if (above.x < 0.0) continue;
            depth_sum += above.x;
            blockers += 1.0;
        }
        if (blockers == 0.0) continue;
        slab[n] = k;
        radius[n] = (depth_sum / blockers - d) * tan_alpha / texel;
        ++n;
    }
    if (n == 0) return 1.0;
    // Each tap reads a slab at the slab's distance, then once more at the distance of the
    // casters it found there: a slab a metre or two deep gives each texel its own.
    float sum = 0.0;
    for (int i = 0; i < kKomorebiKernelTaps; ++i) {
        vec2 offset = komorebi_vogel(i, kKomorebiKernelTaps, rotation);
        float through = 1.0;
        for (int m = 0; m < n && through > 0.0; ++m) {
            float r = radius[m];
            ivec2 q = komorebi_texel_at(centre + offset * r, size);
            vec2 found = komorebi_slab_above(slab[m], q, d + dot(gradient, vec2(q) + 0.5 - centre), bias);
            if (found.x >= 0.0) r = (found.x - d) * tan_alpha / texel;
            // Bilinear, whatever the kernel's size: nearest texels for kernels over 2 or 4
            // texels measured worse (hillside 0.023 and 0.0197 against 0.0193) and no faster.
            through *= komorebi_slab_transmittance_above(slab[m], centre + offset * r, size, centre, d, gradient, bias);
        }
        sum += through;
    }
    return sum / float(kKomorebiKernelTaps);
}
#endif

// How much level `lv` holds the position at light coordinates l: 1 inside, fading to 0
// over `blend` texels before the margin where its V stops being valid.
float komorebi_level_weight(CascadeLevelGpu lv, vec3 l) {
    vec2 t = light_to_texel(lv.ls, l.xy);
    vec2 size = lv.ls.map.xy;
    float inside = min(min(t.x, size.x - t.x), min(t.y, size.y - t.y)) - lv.margin;
    float depth = l.z - lv.ls.map.z;
    if (depth < 0.0 || depth > lv.ls.map.w) return 0.0; // outside the map's depth range
    return clamp(inside / lv.blend, 0.0, 1.0);
}

// The share of V that level lv gives at light coordinates l out of what the finer levels
// left (`left`, lowered by it): the one weighting of the levels, read by
// komorebi_cascade_visibility and by view_tiles.comp, which marks what it will sample.
float komorebi_take_share(CascadeLevelGpu lv, vec3 l, inout float left) {
    float w = komorebi_level_weight(lv, l) * left;
    if (w > 0.0) left -= w;
    return w;
}

// V of an off-ground receiver from level lv's sun map and nearest depths.
float komorebi_level_visibility(CascadeLevelGpu lv, sampler2D sun_map, sampler2D nearest, vec3 n, vec3 l,
                                float tan_alpha, float rotation) {
    if (lv.uniform_visibility >= 0.0) return lv.uniform_visibility;
    return komorebi_off_ground_visibility(lv.ls, sun_map, nearest, l, n, tan_alpha, rotation);
}

// Whether the position `p` (relative to the local origin) lies on the ground plane, where
// its level's V is the answer.
bool komorebi_on_ground(vec3 p) { return abs(p.y) <= kKomorebiGroundTolerance; }

// V at a ground position p from the first `levels` levels: each level's V, bilinear, the
// finest first, each taking its weight of what the finer ones left; beyond the last level
// the module knows of no caster (V = 1). Every method, the joint integral and the
// reference included, has already evaluated there.
float komorebi_cascade_ground_visibility(vec3 p, int levels) {
    float v = 0.0, left = 1.0;
    for (int k = 0; k < levels && left > 0.0; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        vec3 l = to_light(lv.ls, p);
        float w = komorebi_take_share(lv, l, left);
        if (w <= 0.0) continue;
        vec2 uv = light_to_texel(lv.ls, l.xy) / lv.ls.map.xy;
        float vk = lv.uniform_visibility >= 0.0 ? lv.uniform_visibility
                   : k == 0                     ? textureLod(komorebi_visibility0, uv, 0.0).r
                   : k == 1                     ? textureLod(komorebi_visibility1, uv, 0.0).r
                   : k == 2                     ? textureLod(komorebi_visibility2, uv, 0.0).r
                                                : textureLod(komorebi_visibility3, uv, 0.0).r;
        v += w * vk;
    }
    return v + left;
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
        float w = komorebi_take_share(lv, l, left);
        if (w > 0.0) v += w * komorebi_slab_visibility(lv.ls, lv.slabs, l, p.y, n, tan_alpha, rotation);
        first = 1;
    }
#endif
    for (int k = first; k < levels && left > 0.0; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        vec3 l = to_light(lv.ls, p);
        float w = komorebi_take_share(lv, l, left);
        if (w <= 0.0) continue;
        float vk = k == 0   ? komorebi_level_visibility(lv, komorebi_sun_map0, komorebi_nearest0, n, l, tan_alpha, rotation)
                   : k == 1 ? komorebi_level_visibility(lv, komorebi_sun_map1, komorebi_nearest1, n, l, tan_alpha, rotation)
                   : k == 2 ? komorebi_level_visibility(lv, komorebi_sun_map2, komorebi_nearest2, n, l, tan_alpha, rotation)
                            : komorebi_level_visibility(lv, komorebi_sun_map3, komorebi_nearest3, n, l, tan_alpha, rotation);
        v += w * vk;
    }
    return v + left;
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
