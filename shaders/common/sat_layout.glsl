// Where the SAT build keeps its texels. llvmpipe runs a compute shader's invocations in
// SIMD lanes, so a pass that walks down columns (one lane per column) touches a new image
// row, a new page, at every step, and its loads and stores miss: the columns pass cost
// 2-3x the rows pass at 1024^2. Two layouts turn those walks into streams:
//   row sums  banded: bands of 8 rows stored column by column (the 8 texels of a band's
//             column are adjacent), in an image of the map's size read as a flat array.
//             The rows pass (lanes = 8 rows of a band) writes one run of 128 bytes a step,
//             the columns pass (lanes = 8 columns) reads 1 KB runs.
//   SAT       transposed: texel (x, y) at image texel (y, x) of a height x width image, and
//             the T-only buffer at x * height + y, so each column lane writes sequentially.
// Readers of the SAT go through sat_texel() / sat_t_index(); the layouts are exact
// permutations, the sums are the same bits.
#ifndef KOMOREBI_SAT_LAYOUT_GLSL
#define KOMOREBI_SAT_LAYOUT_GLSL

const int kRowSumsBand = 8;

// Row sums of map texel p (map of `size`) in the banded layout, as an image texel.
ivec2 row_sums_texel(ivec2 p, ivec2 size) {
    int band = p.y / kRowSumsBand;
    int rows = min(kRowSumsBand, size.y - kRowSumsBand * band); // the last band may be short
    int flat_index = kRowSumsBand * size.x * band + p.x * rows + (p.y - kRowSumsBand * band);
    return ivec2(flat_index % size.x, flat_index / size.x);
}

// SAT image texel of map texel p (the SAT image is height x width).
ivec2 sat_texel(ivec2 p) { return p.yx; }

// Index of map texel p in the T-only SAT buffer (map of `size`).
int sat_t_index(ivec2 p, ivec2 size) { return p.x * size.y + p.y; }

#endif
