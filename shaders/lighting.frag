#version 460
// Sun irradiance x V x max(0, n.L) plus a sky term, in linear HDR, tonemapped for display.
// Ground receivers read V from the sun-kernel pass; receivers off the ground estimate
// their own (off_ground_visibility).
#extension GL_GOOGLE_include_directive : require
#include "komorebi_visibility.glsl"
#include "lighting.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;
layout(set = 0, binding = 1) uniform sampler2D visibility;  // light-space V, bilinear
layout(set = 0, binding = 2) uniform sampler2D sun_map;     // sums and T (nearest filter)
layout(set = 0, binding = 4) uniform sampler2D sun_nearest; // nearest-caster depth (nearest filter)
layout(set = 0, binding = 3) uniform Frame {
    LightSpaceGpu ls;
    WindGpu wind;
    vec4 sun; // tan(alpha), output (0 shaded, 1 raw V), uniform V (< 0: read the maps), 0
} frame;

// The depth pre-pass (lighting_depth.frag) has already alpha-tested and written the depth:
// the depth EQUAL test runs before this shader, which then shades each pixel once.
layout(early_fragment_tests) in;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec4 out_color;

// A clear day: a warm sun (~5000 K) and a blue sky fill that lights the shade.
const vec3 kSunRadiance = vec3(1.0, 0.9, 0.76) * 3.2;
const vec3 kSky = vec3(0.19, 0.28, 0.5);

// Points of a Vogel (golden-angle) spiral filling the unit disk evenly.
vec2 vogel(int i, int n, float rotation) {
    float r = sqrt((float(i) + 0.5) / float(n));
    float theta = float(i) * 2.39996323 + rotation;
    return r * vec2(cos(theta), sin(theta));
}

const int kSearchTaps = 16;
const int kKernelTaps = 64;

// Receivers off the ground (trunks, the bench, a figure): the kernel pass's V holds for
// the ground's distance to the occluders, not theirs. Here each receiver finds its own t:
// a blocker search over its largest possible kernel that counts only casters nearer the
// sun than itself, then a disk of taps of radius t tan(alpha) (a uniform disk, whatever
// the sun's shape), each tap blocked only by what lies above the receiver.
float off_ground_visibility(vec3 l) {
    vec2 centre = light_to_texel(frame.ls, l.xy);
    vec2 size = frame.ls.map.xy;
    float d = l.z - frame.ls.map.z;
    float texel = frame.ls.L_texel.w;
    float bias = 1.5 * texel + 0.01; // metres along L: the receiver's own surface
    float tan_alpha = frame.sun.x;
    float search = clamp((frame.ls.map.w - d) * tan_alpha / texel, 1.0, 127.0);
    // Interleaved gradient noise rotates the pattern per pixel (deterministic).
    float rotation = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));

    float blockers = 0.0, depth_sum = 0.0;
    for (int i = 0; i < kSearchTaps; ++i) {
        vec2 uv = (centre + vogel(i, kSearchTaps, rotation) * search) / size;
        vec2 extremes = textureLod(sun_nearest, uv, 0.0).rg;
        if (extremes.x <= d + bias) continue; // nothing above the receiver on this ray
        vec4 sums = textureLod(sun_map, uv, 0.0);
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
    float radius = t * tan_alpha / texel;
    if (radius < 0.5) {
        vec2 uv = centre / size;
        return textureLod(sun_nearest, uv, 0.0).r > d + bias ? textureLod(sun_map, uv, 0.0).a : 1.0;
    }
    float sum = 0.0;
    for (int i = 0; i < kKernelTaps; ++i) {
        vec2 uv = (centre + vogel(i, kKernelTaps, rotation) * radius) / size;
        float nearest = textureLod(sun_nearest, uv, 0.0).r;
        sum += nearest > d + bias ? textureLod(sun_map, uv, 0.0).a : 1.0;
    }
    return sum / float(kKernelTaps);
}

vec3 tonemap(vec3 hdr) { return hdr / (1.0 + hdr); }

void main() {
    vec4 albedo = pc.base_color;
    if (pc.material.w > 0.5) albedo.rgb *= texture(base_color, in_uv).rgb;

    vec3 n = normalize(in_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 L = pc.sun_dir_scale.xyz;
    float ndotl = max(dot(n, L), 0.0);
    bool measuring = frame.sun.y == 1.0; // measurement mode: V itself, unlit
    // Facing away from the sun, V is multiplied by 0: skip its taps (about half of the
    // double-sided leaves' fragments).
    bool needs_v = pc.sun_dir_scale.w > 0.0 && (measuring || ndotl > 0.0);
    float v = 0.0;
    if (needs_v && frame.sun.z >= 0.0) {
        v = frame.sun.z; // a skipped frame: the same V everywhere
    } else if (needs_v) {
        // Outside the sun map the module knows of no caster (the map covers every ray
        // from the receivers it was fitted to): fully lit.
        vec2 uv = komorebi_visibility_uv(frame.ls, in_position);
        bool mapped = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
        bool ground = in_position.y < 1e-3;
        v = !mapped ? 1.0
            : ground ? komorebi_ground_visibility(frame.ls, visibility, in_position)
                     : off_ground_visibility(to_light(frame.ls, in_position));
    }
    if (measuring) {
        out_color = vec4(v, v, v, 1.0);
        return;
    }
    vec3 hdr = albedo.rgb * (kSunRadiance * pc.sun_dir_scale.w * ndotl * v + kSky * (0.6 + 0.4 * n.y));
    vec3 ldr = tonemap(hdr);
    // The render target is sRGB; the thesis's display curve y = x^(1/2) is applied here
    // and pre-compensated for the sRGB encode.
    if (pc.base_color.w > 0.5) ldr = pow(pow(ldr, vec3(0.5)), vec3(2.2));
    out_color = vec4(ldr, 1.0);
}
