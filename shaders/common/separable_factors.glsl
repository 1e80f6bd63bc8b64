// The separable method's kernel factors (engine/komorebi/src/methods/separable.cpp): the sun
// shape K ~ sum_j row_j[y] col_j[x] on an n-cell grid over its 2 alpha square, uploaded
// as running sums so that a tap's weight is the factor's exact integral over the tap's
// footprint (what brute's mipmapped shape gives it), at any kernel radius.
//
// Include after sun_kernel.glsl. The rank and the cell count are specialization constants:
// loops over the terms unroll and the per-term arrays stay in registers (lavapipe spills
// dynamically indexed arrays to memory, ~10x slower).
#ifndef KOMOREBI_SEPARABLE_FACTORS_GLSL
#define KOMOREBI_SEPARABLE_FACTORS_GLSL

const int kMaxRank = 8;
const int kAxisColumns = 0; // horizontal factors, along +R (dx)
const int kAxisRows = 1;    // vertical factors, row 0 = the zenith side (dy < 0)

// (rank x 2 axes x (n + 1)) running sums: cumulative[(j * 2 + axis) * (n + 1) + m] is the
// sum of the first m cells of term j's factor on that axis.
layout(set = 0, binding = 2, std430) readonly buffer Factors { float cumulative[]; };

layout(constant_id = 0) const int kRank = 1;   // terms, 1..kMaxRank
layout(constant_id = 1) const int kCells = 64; // n

int factor_cells() { return kCells; }

// Running sum of term j's factor at continuous cell position u (clamped to [0, n]).
float factor_cdf(int j, int axis, float u) {
    int n = factor_cells();
    u = clamp(u, 0.0, float(n));
    int i = min(int(u), n - 1);
    int base = (j * 2 + axis) * (n + 1) + i;
    return mix(cumulative[base], cumulative[base + 1], u - float(i));
}

// Taps from -reach to reach cover the kernel's support [-r, r].
int tap_reach(float r) { return int(ceil(r + 0.5)); }

// Running sum of term j's factor up to the tap boundary b (texels from the centre) at
// radius r. The tap at whole offset d spans [d - 1/2, d + 1/2], so its weight, the factor
// integrated over its footprint, is boundary_cdf(d + 1/2) - boundary_cdf(d - 1/2); loops
// carry each boundary over to the next tap.
float boundary_cdf(int j, int axis, float b, float r) {
    float n = float(factor_cells());
    return factor_cdf(j, axis, 0.5 * n + b * n / (2.0 * r));
}

// Sum of term j's weights over the taps d0..d1 (inclusive), in O(1).
float taps_weight(int j, int axis, int d0, int d1, float r) {
    return boundary_cdf(j, axis, float(d1) + 0.5, r) - boundary_cdf(j, axis, float(d0) - 0.5, r);
}

#endif
