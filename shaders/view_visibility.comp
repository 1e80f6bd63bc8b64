#version 460
// Per-pixel sun visibility for whatever the camera sees: the host's depth buffer gives each
// pixel's position, the finest cascade level that holds it gives V there, and the pixel
// fades into the next coarser level near a level's edge, so no seam shows. V is written
// before n.L and before the eclipse's dimming (Lighting::sun_scale), as engines consume a
// sun-shadow mask. docs/design.md#per-pixel-visibility.
//
// Ground receivers (y = 0) read their level's light-space V, which every kernel method
// computed for the ground's own distance to its occluders. Any other receiver (a trunk, a
// table top, a hillside) finds its own distance: a blocker search that counts only casters
// nearer the sun than itself, then a disk of taps of radius t tan(alpha), each blocked only
// by what lies above the receiver, so no receiver shades itself.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D view_depth; // nearest
layout(std430, set = 0, binding = 1) readonly buffer Levels { ViewLevel level[]; };
// Per level k: light-space V (bilinear), the sun map's sums and T and its nearest and
// farthest caster depths (nearest filter). Unused levels repeat level 0's images.
layout(set = 0, binding = 2) uniform sampler2D visibility0;
layout(set = 0, binding = 3) uniform sampler2D visibility1;
layout(set = 0, binding = 4) uniform sampler2D visibility2;
layout(set = 0, binding = 5) uniform sampler2D visibility3;
layout(set = 0, binding = 6) uniform sampler2D sun_map0;
layout(set = 0, binding = 7) uniform sampler2D sun_map1;
layout(set = 0, binding = 8) uniform sampler2D sun_map2;
layout(set = 0, binding = 9) uniform sampler2D sun_map3;
layout(set = 0, binding = 10) uniform sampler2D nearest0;
layout(set = 0, binding = 11) uniform sampler2D nearest1;
layout(set = 0, binding = 12) uniform sampler2D nearest2;
layout(set = 0, binding = 13) uniform sampler2D nearest3;
layout(set = 0, binding = 14, r16) uniform writeonly image2D mask;
layout(set = 0, binding = 15, rgba32f) uniform writeonly image2D positions;

layout(push_constant) uniform PushBlock { ViewVisibilityPush pc; };

// Metres within which a reconstructed position counts as lying on the ground plane.
const float kGroundTolerance = 2e-3;

// Points of a Vogel (golden-angle) spiral filling the unit disk evenly.
vec2 vogel(int i, int n, float rotation) {
    float r = sqrt((float(i) + 0.5) / float(n));
    float theta = float(i) * 2.39996323 + rotation;
    return r * vec2(cos(theta), sin(theta));
}

const int kSearchTaps = 16;
const int kKernelTaps = 64;

// The texel under continuous texel coordinates t, clamped to the map (nearest filtering
// through texelFetch: on a CPU driver a sampler's filtering costs several times more).
ivec2 texel_at(vec2 t, vec2 size) { return clamp(ivec2(floor(t)), ivec2(0), ivec2(size) - 1); }

// Transmittance toward the sun at continuous texel coordinates t for a receiver at depth
// d_above (its depth plus the bias): each of the four texels around t blocks only where a
// caster lies above the receiver, and the four blend bilinearly. Nearest texels would
// quantize a kernel of a few texels to whole texels and make V step as the receiver moves.
float transmittance_above(sampler2D sun_map, sampler2D nearest, vec2 t, vec2 size, float d_above) {
    vec2 f = t - 0.5;
    vec2 corner = floor(f);
    vec2 w = f - corner;
    vec2 uv = (corner + 1.0) / size; // the corner the four texels share
    vec4 n = textureGather(nearest, uv, 0);
    vec4 T = textureGather(sun_map, uv, 3);
    vec4 v = mix(vec4(1.0), T, greaterThan(n, vec4(d_above)));
    // Gather order: (i0, j1), (i1, j1), (i1, j0), (i0, j0).
    return mix(mix(v.w, v.z, w.x), mix(v.x, v.y, w.x), w.y);
}

// V of a receiver off the ground at light coordinates l (lateral a, b and depth d).
float off_ground_visibility(LightSpaceGpu ls, sampler2D sun_map, sampler2D nearest, vec3 l, float rotation) {
    vec2 centre = light_to_texel(ls, l.xy);
    vec2 size = ls.map.xy;
    float d = l.z - ls.map.z;
    float texel = ls.L_texel.w;
    float bias = 1.5 * texel + 0.01; // metres along L: the receiver's own surface
    float search = clamp((ls.map.w - d) * pc.tan_alpha / texel, 1.0, 127.0);

    float blockers = 0.0, depth_sum = 0.0;
    for (int i = 0; i < kSearchTaps; ++i) {
        ivec2 tap = texel_at(centre + vogel(i, kSearchTaps, rotation) * search, size);
        vec2 extremes = texelFetch(nearest, tap, 0).rg;
        if (extremes.x <= d + bias) continue; // nothing above the receiver on this ray
        vec4 sums = texelFetch(sun_map, tap, 0);
        // The opacity-weighted mean counts every caster on the ray. Use it when every caster
        // lies above the receiver; when the lowest is the receiver's own surface, take one
        // opaque layer at its depth out; when casters lie below the receiver too, the mean
        // cannot be split, and the nearest caster's depth stands in (exact for one layer,
        // too far for a deep canopy).
        float lowest = -extremes.y;
        float mean = sums.y > 0.0 ? sums.x / sums.y : extremes.x;
        if (abs(lowest - d) <= bias && sums.y > 1.0)
            mean = (sums.x - lowest) / (sums.y - 1.0);
        else if (lowest < d - bias)
            mean = extremes.x;
        depth_sum += mean > d + bias ? mean : extremes.x;
        blockers += 1.0;
    }
    if (blockers == 0.0) return 1.0;
    float t = depth_sum / blockers - d;
    float radius = t * pc.tan_alpha / texel;
    if (radius < 0.5) return transmittance_above(sun_map, nearest, centre, size, d + bias);
    float sum = 0.0;
    for (int i = 0; i < kKernelTaps; ++i)
        sum += transmittance_above(sun_map, nearest, centre + vogel(i, kKernelTaps, rotation) * radius, size, d + bias);
    return sum / float(kKernelTaps);
}

// How much level `lv` holds the position at light coordinates l: 1 inside, fading to 0
// over `blend` texels before the margin where its V stops being valid.
float level_weight(ViewLevel lv, vec3 l) {
    vec2 t = light_to_texel(lv.ls, l.xy);
    vec2 size = lv.ls.map.xy;
    float inside = min(min(t.x, size.x - t.x), min(t.y, size.y - t.y)) - lv.margin;
    float depth = l.z - lv.ls.map.z;
    if (depth < 0.0 || depth > lv.ls.map.w) return 0.0; // outside the map's depth range
    return clamp(inside / lv.blend, 0.0, 1.0);
}

float level_visibility(ViewLevel lv, sampler2D visibility, sampler2D sun_map, sampler2D nearest, vec3 p, vec3 l,
                       float rotation) {
    if (lv.uniform_visibility >= 0.0) return lv.uniform_visibility;
    if (abs(p.y) <= kGroundTolerance)
        return textureLod(visibility, light_to_texel(lv.ls, l.xy) / lv.ls.map.xy, 0.0).r;
    return off_ground_visibility(lv.ls, sun_map, nearest, l, rotation);
}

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
    // Interleaved gradient noise turns each pixel's tap pattern (deterministic).
    float rotation = 6.2831853 * fract(52.9829189 * fract(dot(vec2(pixel) + 0.5, vec2(0.06711056, 0.00583715))));

    if (pc.origin.w >= 0.0) { // no light space this frame (the sun is down)
        imageStore(mask, pixel, vec4(pc.origin.w));
        if (pc.write_positions == 1) imageStore(positions, pixel, vec4(p + pc.origin.xyz, 1.0));
        return;
    }
    // Finest level first: each takes its weight of what the finer ones left; beyond the
    // last level the module knows of no caster (V = 1).
    float v = 0.0, left = 1.0;
    for (int k = 0; k < pc.levels && left > 0.0; ++k) {
        ViewLevel lv = level[k];
        vec3 l = to_light(lv.ls, p);
        float w = level_weight(lv, l) * left;
        if (w <= 0.0) continue;
        float vk = k == 0   ? level_visibility(lv, visibility0, sun_map0, nearest0, p, l, rotation)
                   : k == 1 ? level_visibility(lv, visibility1, sun_map1, nearest1, p, l, rotation)
                   : k == 2 ? level_visibility(lv, visibility2, sun_map2, nearest2, p, l, rotation)
                            : level_visibility(lv, visibility3, sun_map3, nearest3, p, l, rotation);
        v += w * vk;
        left -= w;
    }
    v += left;
    imageStore(mask, pixel, vec4(v));
    if (pc.write_positions == 1) imageStore(positions, pixel, vec4(p + pc.origin.xyz, 1.0));
}
