#version 460
// pcss: the soft-shadow baseline engines ship today (percentage-closer soft shadows,
// Fernando 2005), run on the same sun map as the module's methods so the benchmark can
// put both on one chart. Per receiver texel:
//   1. blocker search: Poisson-disk taps of the nearest-caster depth over the largest
//      kernel the receiver could have; the mean depth of the taps that lie between the
//      receiver and the sun gives t, and the physically sized radius r = t tan(alpha);
//   2. PCF: the share of Poisson-disk taps within r whose depth test passes.
// Taps are rotated per texel (a hash), which turns banding into noise, as engines do.
// The shape is always a disk: limb darkening, eclipses and sun images are ignored, and
// partial opacity is a binary depth test. Both are what the baseline gives up. An engine's
// depth map alpha-tests a leaf at the texel's centre, which blocks the texel with the
// probability that the leaves cover it; the sun map keeps that coverage (T = the share left
// open), so a texel here blocks where T is at most a per-texel noise value in [0, 1): with
// probability 1 - T, as the engine's map would.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D nearest; // -1 where no caster
layout(set = 0, binding = 1, std430) readonly buffer Taps { vec2 taps[]; }; // unit-disk Poisson disks of every size
layout(set = 0, binding = 2, r32f) uniform writeonly image2D visibility;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D sun_map; // T in .w

layout(push_constant) uniform PushBlock { PcssPush pc; };

ivec2 map_size() { return ivec2(pc.ls.map.xy); }

// Interleaved gradient noise (Jimenez 2014): a cheap per-texel number in [0, 1), spread
// evenly over any small neighbourhood.
float interleaved_gradient_noise(ivec2 p) {
    return fract(52.9829189 * fract(dot(vec2(p), vec2(0.06711056, 0.00583715))));
}

// The nearest caster's depth at p as an engine's depth map holds it: -1 where the texel's
// alpha test would find no caster.
float depth_at(ivec2 p) {
    p = clamp(p, ivec2(0), map_size() - 1);
    return imageLoad(sun_map, p).w <= interleaved_gradient_noise(world_texel(pc.ls, p)) ? imageLoad(nearest, p).r : -1.0;
}

// A per-texel rotation angle of the tap pattern, keyed by the texel's place in the world.
float rotation_angle(ivec2 p) { return 6.2831853 * interleaved_gradient_noise(world_texel(pc.ls, p)); }

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    float d_recv = ground_depth(pc.ls, texel_centre(pc.ls, p)) - pc.ls.map.z;
    float limit = d_recv + pc.depth_bias; // casters deeper than this lie toward the sun
    float to_texels = pc.tan_alpha / pc.ls.L_texel.w;
    float a = rotation_angle(p);
    mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));

    // 1. Blocker search over the largest possible kernel.
    float search = min(max(pc.ls.map.w - d_recv, 0.0) * to_texels, pc.max_radius);
    float blocker_sum = 0.0;
    int blockers = 0;
    for (int i = 0; i < pc.blocker_taps; ++i) {
        float d = depth_at(p + ivec2(round(rot * taps[pc.blocker_first + i] * search)));
        if (d > limit) {
            blocker_sum += d;
            ++blockers;
        }
    }
    float v = 1.0;
    if (blockers > 0) {
        float r = min((blocker_sum / float(blockers) - d_recv) * to_texels, pc.max_radius);
        if (r < 0.5) {
            v = depth_at(p) > limit ? 0.0 : 1.0; // below half a texel: the hard shadow
        } else {
            // 2. Percentage-closer filtering at the physically sized radius.
            int lit = 0;
            for (int i = 0; i < pc.pcf_taps; ++i)
                lit += depth_at(p + ivec2(round(rot * taps[pc.pcf_first + i] * r))) > limit ? 0 : 1;
            v = float(lit) / float(pc.pcf_taps);
        }
    }
    imageStore(visibility, p, vec4(v));
}
