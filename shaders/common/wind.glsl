// The one wind displacement every caster-drawing pass applies (sun pass, main view), so
// the shadows and the leaves move identically. Time arrives wrapped to [0, kWindPeriod)
// in double on the CPU (kmr::make_wind_gpu, komorebi/settings.hpp); every frequency here is a whole number
// of cycles per period, so the motion is continuous across the wrap and fp32 keeps its
// precision after days of run time.
//
// Four motions, all scaled by the strength (0 = exactly still):
//   lean     the whole tree bows downwind with the gust envelope (trunk and branches);
//   sway     a slow oscillation along and across the wind, a wave that travels downwind;
//   bend     faster, smaller bending of the outer branches (weight squared);
//   flutter  leaf tips flap around their petioles at a few Hz, each leaf its own phase.
// Displacements are proportional to the per-vertex branch weight (cumulative flexibility,
// continuous across branch junctions) and take their spatial phase from the vertex
// position, which is continuous too, so branches never tear apart.
#ifndef KOMOREBI_WIND_GLSL
#define KOMOREBI_WIND_GLSL

#include "komorebi/limits.h"
#include "wind_model.h"

const float kWindPeriod = KOMOREBI_WIND_PERIOD; // seconds (komorebi/limits.h)
const float kTau = 6.28318530718;

struct WindGpu {
    vec4 dir_strength; // direction the wind blows toward (x, z, unit), strength, flutter amount
    vec4 time_gust;    // wrapped time in [0, kWindPeriod), gust cycles per period, 0, 0
};

// Sine with a frequency quantised to whole cycles per period.
float periodic(float cycles_per_period, float t, float phase) {
    return sin(kTau * (round(cycles_per_period) * t / kWindPeriod + phase));
}

// pivot: the point the vertex's branch bends around; w = (branch weight, flutter
// weight, per-leaf phase in [0, 1)); instance_phase in [0, 1) shifts the whole tree's
// motion (caster_instance.glsl: 0 for a mesh placed once).
vec3 wind_displace(vec3 p, vec3 pivot, vec3 w, WindGpu wind, float instance_phase) {
    float strength = wind.dir_strength.z;
    if (strength == 0.0) return p;
    float t = wind.time_gust.x;
    vec3 dir = vec3(wind.dir_strength.x, 0.0, wind.dir_strength.y);
    vec3 across = vec3(-dir.z, 0.0, dir.x);
    // Gusts roll downwind: the phase falls by one cycle every 12 m along the wind.
    float along = dot(p.xz, dir.xz) / 12.0 + instance_phase;
    float g = max(wind.time_gust.y, 1.0);
    float gust = KOMOREBI_WIND_GUST_FLOOR + KOMOREBI_WIND_GUST_SWING * (0.5 + 0.5 * periodic(g, t, -along)) *
                                                (0.6 + 0.4 * periodic(2.0 * g + 1.0, t, 0.31 - along));
    float weight = w.x * strength;

    // Lean and sway of trunk and branches (metres at a twig tip for strength 1).
    float lean = KOMOREBI_WIND_LEAN * gust;
    float sway_along = KOMOREBI_WIND_SWAY_ALONG * periodic(KOMOREBI_WIND_SWAY_ALONG_CYCLES, t, -1.7 * along);
    float sway_across = KOMOREBI_WIND_SWAY_ACROSS * periodic(KOMOREBI_WIND_SWAY_ACROSS_CYCLES, t, 0.25 - 1.3 * along);
    vec3 move = weight * gust * ((lean + sway_along) * dir + sway_across * across);
    // Outer branches bend faster and on their own phase (from where their pivot sits).
    float bend_phase = fract(dot(pivot, vec3(0.37, 0.11, 0.53))) + instance_phase;
    move += w.x * weight * gust * KOMOREBI_WIND_BEND * periodic(KOMOREBI_WIND_BEND_CYCLES, t, bend_phase) *
            (dir + vec3(0.0, KOMOREBI_WIND_BEND_RISE, 0.0));
    // Branches swing on arcs: what leans out drops a little.
    move.y -= 0.5 * dot(move.xz, move.xz) / max(length(p - pivot), 0.5);

    // Leaf flutter: the tip flaps up and down, plus a little twist across the wind.
    float flutter = w.y * wind.dir_strength.w * strength * gust;
    float leaf_phase = w.z + instance_phase;
    float flap = periodic(KOMOREBI_WIND_FLAP_CYCLES, t, leaf_phase) +
                 KOMOREBI_WIND_FLAP2 * periodic(KOMOREBI_WIND_FLAP2_CYCLES, t, 3.0 * leaf_phase + 0.2);
    move += flutter * KOMOREBI_WIND_FLUTTER * flap * (vec3(0.0, 1.0, 0.0) + KOMOREBI_WIND_TWIST * across);
    return p + move;
}

vec3 wind_displace(vec3 p, vec3 pivot, vec3 w, WindGpu wind) {
    return wind_displace(p, pivot, w, wind, 0.0);
}

#endif
