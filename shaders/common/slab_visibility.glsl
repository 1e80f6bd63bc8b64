// V of a receiver off the ground in level 0 from layered's height slab maps: each slab above
// the receiver gets its own distance to it, so a table top under a crown is not shaded as if
// the whole canopy lay at one height. Only with KOMOREBI_CASCADE_SLAB_BINDING (its bindings are
// in cascade_bindings.glsl).
#ifndef KOMOREBI_SLAB_VISIBILITY_GLSL
#define KOMOREBI_SLAB_VISIBILITY_GLSL

#include "cascade_bindings.glsl"
#include "off_ground_visibility.glsl"

#ifdef KOMOREBI_CASCADE_SLAB_BINDING
const int kKomorebiMaxSlabs = KOMOREBI_MAX_SLABS;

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

#endif
