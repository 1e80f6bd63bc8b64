#pragma once
// Binary decompositions of a sun kernel for the summed-area-table method: a binary kernel
// is exact as a set of row spans over row prefix sums; a graded one is a weighted sum of
// nested iso-level binary layers. Everything is flat (ints and floats) for upload.
//
// Span coordinates are texel offsets from the kernel centre in kernel-image order:
// dy < 0 is the top (+U, zenith side), dx > 0 is +R. The gather form
// V(x) = sum S(delta) T(x + t delta) (docs/design.md#convolution-form) reads T at
// light-space offset dx R - dy U.

#include "komorebi/sun/shape.hpp"

#include <cstdint>
#include <vector>

namespace kmr::sun {

/// The covered intervals of each row of a binary (2r+1)^2 kernel. A row may hold several
/// spans (a crescent's horns) or none.
struct RowSpans {
    int radius = 0;             ///< kernel is (2 radius + 1)^2 texels
    std::vector<int32_t> spans; ///< 3 per span: dy, x0, x1 (inclusive), each in [-r, r]
    int texel_count = 0;        ///< covered texels: sum of x1 - x0 + 1

    /// Number of spans.
    size_t count() const { return spans.size() / 3; }
};

/// Row spans of a binary mask of n x n texels (n odd, row-major, non-zero = covered).
/// Throws kmr::InputError when n is even or < 1 or the mask size is not n*n.
RowSpans row_spans(const std::vector<uint8_t>& mask, int n);

/// Row spans of `kernel` thresholded at `threshold` times its peak weight (0.5: cells at
/// least half covered for a disk). Throws kmr::InputError for an even n or a threshold
/// outside (0, 1].
RowSpans row_spans(const KernelImage& kernel, double threshold = 0.5);

/// A graded kernel as nested binary layers: K ~ sum_l weights[l] * masks_l, where layer l
/// covers the cells with K >= thresholds[l]. Weights are least-squares fitted, then scaled
/// so the layers' total weight is exactly 1 (the method must not change the mean).
struct IsoLayers {
    int n = 0;
    int levels = 0;                 ///< non-empty layers kept
    std::vector<double> thresholds; ///< per layer, in kernel weight units, ascending
    std::vector<float> weights;     ///< per layer: weight of each covered texel
    std::vector<uint8_t> masks;     ///< levels * n * n, layer-major
    double frobenius_error = 0.0;   ///< vs kernel.values
    double max_abs_error = 0.0;
};

/// Splits `kernel` into `levels` iso layers at thresholds (l - 1/2) / levels * peak.
/// Throws kmr::InputError for levels outside [1, 64].
IsoLayers iso_layers(const KernelImage& kernel, int levels);

/// Spans for every integer kernel radius 0..max_radius, ready for one storage buffer:
/// radius r owns spans [offsets[r], offsets[r+1]); span i is the box of rows dy0..dy1 and
/// columns x0..x1, (dy0, x0, x1, dy1) at spans[4i..4i+3], with per-texel weight
/// weights[i]; per radius, sum weights[i] * (x1 - x0 + 1) * (dy1 - dy0 + 1) = 1 (so an
/// open sky gives V = 1). Up to kRowSpansUpToRadius every box is one row (exact: two reads
/// of a row prefix sum); above it the rows are grouped into kStripCount strips (four reads
/// of the SAT each), so a kernel costs the same at any larger radius. A pixel whose sun
/// radius is r texels blends the entries for floor(r) and floor(r) + 1.
struct SpanTable {
    int max_radius = 0;
    int levels = 0;                    ///< layers requested (1 for binary shapes)
    std::vector<int32_t> offsets;      ///< max_radius + 2 entries
    std::vector<int32_t> spans;        ///< 4 per span
    std::vector<float> weights;        ///< 1 per span
    std::vector<double> max_abs_error; ///< per radius, layered vs rasterized kernel

    size_t count() const { return weights.size(); }
};

/// Binary shapes at radii from this up are one thresholded layer; smaller kernels (and
/// graded shapes at every radius) use iso layers of the anti-aliased rasterization.
constexpr int kGradedEdgeBelowRadius = 8;

/// Largest radius whose table is exact row spans; larger kernels are kStripCount strips.
constexpr int kRowSpansUpToRadius = 16;
constexpr int kStripCount = 33;

/// Row boundaries of the strips of a kernel of `radius` (rows 0..2 radius, top down):
/// strip s holds rows edges[s] .. edges[s+1] - 1. One row per strip up to
/// kRowSpansUpToRadius, else at most kStripCount strips at equal steps of the polar angle,
/// symmetric about the centre row.
std::vector<int> strip_edges(int radius);

/// Builds the table; binary shapes use one layer (threshold 1/2) from
/// kGradedEdgeBelowRadius up, `levels` layers below it; graded shapes always `levels`.
/// A fully eclipsed shape gives empty span lists. Throws kmr::InputError for max_radius
/// outside [0, 1024] or levels outside [1, 64].
SpanTable build_span_table(const Shape& shape, int max_radius, int levels = 4);

} // namespace kmr::sun
