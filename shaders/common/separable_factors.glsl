// The separable method's kernel factors (engine/komorebi/separable_kernel.hpp): the sun
// shape K ~ sum_j row_j[y] col_j[x] on an n-cell grid over its 2 alpha square, uploaded
// as running sums so that a tap's weight is the factor's exact integral over the tap's
// footprint (what brute's mipmapped shape gives it), at any kernel radius.
//
// Include after sun_kernel.glsl: pc.table = (n cells, rank, 0, 0).
#ifndef KOMOREBI_SEPARABLE_FACTORS_GLSL
#define KOMOREBI_SEPARABLE_FACTORS_GLSL

const int kMaxRank = 8;
const int kAxisColumns = 0; // horizontal factors, along +R (dx)
const int kAxisRows = 1;    // vertical factors, row 0 = the zenith side (dy < 0)

// (rank x 2 axes x (n + 1)) running sums: cumulative[(j * 2 + axis) * (n + 1) + m] is the
// sum of the first m cells of term j's factor on that axis.
layout(set = 0, binding = 2, std430) readonly buffer Factors { float cumulative[]; };

int factor_cells() { return pc.table.x; }
int factor_rank() { return pc.table.y; }

// Running sum of term j's factor at continuous cell position u (clamped to [0, n]).
float factor_cdf(int j, int axis, float u) {
    int n = factor_cells();
    u = clamp(u, 0.0, float(n));
    int i = min(int(u), n - 1);
    int base = (j * 2 + axis) * (n + 1) + i;
    return mix(cumulative[base], cumulative[base + 1], u - float(i));
}

// Weight of term j on `axis` for the tap at whole offset d (texels) of a kernel of radius
// r texels: the factor integrated over [d - 1/2, d + 1/2] / (2 r) of the square.
float tap_weight(int j, int axis, int d, float r) {
    float n = float(factor_cells());
    float cells_per_texel = n / (2.0 * r);
    float centre = 0.5 * n;
    return factor_cdf(j, axis, centre + (float(d) + 0.5) * cells_per_texel) -
           factor_cdf(j, axis, centre + (float(d) - 0.5) * cells_per_texel);
}

// Taps from -reach to reach cover the kernel's support [-r, r].
int tap_reach(float r) { return int(ceil(r + 0.5)); }

#endif
