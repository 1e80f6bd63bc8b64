// The one wind displacement every caster-drawing pass applies (sun pass, main view), so
// the shadows and the leaves move identically. Time arrives wrapped to [0, kWindPeriod)
// in double on the CPU; every frequency here is a whole number of cycles per period, so
// the motion is continuous across the wrap and fp32 keeps its precision after days.
#ifndef KOMOREBI_WIND_GLSL
#define KOMOREBI_WIND_GLSL

const float kWindPeriod = 120.0; // seconds; keep in sync with engine/komorebi/wind.hpp
const float kTau = 6.28318530718;

struct WindGpu {
    vec4 dir_strength; // direction (x, z, unit), strength (0 = still), flutter amount
    vec4 time_gust;    // wrapped time, gust frequency (cycles per period), 0, 0
};

// Sine with a frequency quantised to whole cycles per period.
float periodic(float cycles_per_period, float t, float phase) {
    return sin(kTau * (round(cycles_per_period) * t / kWindPeriod + phase));
}

// pivot: the point the vertex's branch bends around; w = (branch weight, flutter
// weight, per-leaf phase in [0, 1)).
vec3 wind_displace(vec3 p, vec3 pivot, vec3 w, WindGpu wind) {
    float strength = wind.dir_strength.z;
    if (strength == 0.0) return p;
    float t = wind.time_gust.x;
    vec3 dir = vec3(wind.dir_strength.x, 0.0, wind.dir_strength.y);
    float gust = 0.65 + 0.35 * periodic(wind.time_gust.y, t, 0.0) * periodic(wind.time_gust.y * 0.5 + 3.0, t, 0.3);
    vec3 rel = p - pivot;
    // Branches lean downwind and sway; the lean grows with the distance from the pivot.
    float sway = w.x * strength * gust * (0.6 + 0.4 * periodic(60.0, t, w.z));
    vec3 bend = dir * sway * 0.04 * length(rel);
    // Leaves flutter fast and small around their own axis, each with its own phase.
    float flutter = w.y * wind.dir_strength.w * strength * periodic(420.0, t, w.z * 7.0);
    vec3 flap = vec3(0.25, 1.0, -0.35) * flutter * 0.015;
    return p + bend + flap;
}

#endif
