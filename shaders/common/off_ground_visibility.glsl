// V of a receiver off the ground from one sun map: a blocker search for its distance t to the
// casters above its own plane, then a disk of taps of radius t tan(alpha) (a Vogel spiral)
// over the transmittance above that plane; with no filter taps, the hard shadow at its own
// height. komorebi_cascades.glsl runs it per level with the level's taps
// (CascadeLevelGpu::off_ground); slab maps (slab_visibility.glsl) refine it per height slab.
#ifndef KOMOREBI_OFF_GROUND_VISIBILITY_GLSL
#define KOMOREBI_OFF_GROUND_VISIBILITY_GLSL

#include "komorebi/limits.h"
#include "light_space.glsl"

// The slabs' taps (slab_visibility.glsl) and a level's by default (kmr::OffGroundKernel).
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
// unit normal n (either side): `search_taps` taps find its distance, `kernel_taps` filter
// (0: the hard shadow at its own position, no search).
float komorebi_off_ground_visibility(LightSpaceGpu ls, sampler2D sun_map, sampler2D nearest, vec3 l, vec3 normal,
                                     float tan_alpha, float rotation, int search_taps, int kernel_taps) {
    vec2 centre = light_to_texel(ls, l.xy);
    vec2 size = ls.map.xy;
    float d = l.z - ls.map.z;
    float texel = ls.L_texel.w;
    float bias = 1.5 * texel + 0.01; // metres along L: the receiver's own surface
    vec2 gradient = komorebi_plane_gradient(ls, normal);
    if (kernel_taps == 0) return komorebi_transmittance_above(sun_map, nearest, centre, size, centre, d + bias, gradient);
    float search = clamp((ls.map.w - d) * tan_alpha / texel, 1.0, float(KOMOREBI_MAX_KERNEL_RADIUS));

    float blockers = 0.0, depth_sum = 0.0;
    for (int i = 0; i < search_taps; ++i) {
        ivec2 tap = komorebi_texel_at(centre + komorebi_vogel(i, search_taps, rotation) * search, size);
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
    for (int i = 0; i < kernel_taps; ++i)
        sum += komorebi_transmittance_above(sun_map, nearest,
                                            centre + komorebi_vogel(i, kernel_taps, rotation) * radius, size, centre,
                                            d + bias, gradient);
    return sum / float(kernel_taps);
}

#endif
