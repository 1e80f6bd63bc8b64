#include "komorebi/sun/spans.hpp"

#include "komorebi/base/error.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

namespace kmr::sun {
namespace {

void require_odd(int n) {
    if (n < 1 || n % 2 == 0)
        throw InputError("kernel size n: must be odd and >= 1 for row spans, got " + std::to_string(n));
}

void require_levels(int levels) {
    if (levels < 1 || levels > 64) throw InputError("levels: must be in [1, 64], got " + std::to_string(levels));
}

double peak_of(const KernelImage& k) {
    return k.values.empty() ? 0.0 : *std::max_element(k.values.begin(), k.values.end());
}

} // namespace

RowSpans row_spans(const std::vector<uint8_t>& mask, int n) {
    require_odd(n);
    if (mask.size() != static_cast<size_t>(n) * n)
        throw InputError("mask: must hold n*n = " + std::to_string(n * n) + " entries, got " +
                         std::to_string(mask.size()));
    RowSpans out;
    out.radius = n / 2;
    for (int y = 0; y < n; ++y) {
        const uint8_t* row = &mask[static_cast<size_t>(y) * n];
        for (int x = 0; x < n;) {
            if (!row[x]) {
                ++x;
                continue;
            }
            const int x0 = x;
            while (x < n && row[x])
                ++x;
            out.spans.insert(out.spans.end(), {y - out.radius, x0 - out.radius, x - 1 - out.radius});
            out.texel_count += x - x0;
        }
    }
    return out;
}

RowSpans row_spans(const KernelImage& kernel, double threshold) {
    require_odd(kernel.n);
    if (!(threshold > 0.0 && threshold <= 1.0))
        throw InputError("threshold: must be in (0, 1] of the peak weight, got " + std::to_string(threshold));
    const double cut = threshold * peak_of(kernel);
    std::vector<uint8_t> mask(kernel.values.size());
    for (size_t i = 0; i < mask.size(); ++i)
        mask[i] = cut > 0.0 && kernel.values[i] >= cut ? 1 : 0;
    return row_spans(mask, kernel.n);
}

IsoLayers iso_layers(const KernelImage& kernel, int levels) {
    require_levels(levels);
    const size_t cells = kernel.values.size();
    const double peak = peak_of(kernel);
    IsoLayers out;
    out.n = kernel.n;
    if (!(peak > 0.0)) return out; // fully eclipsed: nothing to cover

    std::vector<int> area; // layers are nested, so |B_l & B_m| = area[max(l, m)]
    for (int l = 1; l <= levels; ++l) {
        const double cut = (l - 0.5) / levels * peak;
        std::vector<uint8_t> m(cells);
        int count = 0;
        for (size_t i = 0; i < cells; ++i)
            count += m[i] = kernel.values[i] >= cut ? 1 : 0;
        // Skip empty layers and layers identical to the previous one (no new information).
        if (count == 0 || (!area.empty() && count == area.back())) continue;
        out.thresholds.push_back(cut);
        out.masks.insert(out.masks.end(), m.begin(), m.end());
        area.push_back(count);
    }
    out.levels = static_cast<int>(area.size());

    // Least squares: G w = b with G_lm = |B_l & B_m| and b_l = sum of K over B_l.
    const int L = out.levels;
    Eigen::MatrixXd G(L, L);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(L);
    for (int l = 0; l < L; ++l) {
        for (int m = 0; m < L; ++m)
            G(l, m) = area[static_cast<size_t>(std::max(l, m))];
        for (size_t i = 0; i < cells; ++i)
            if (out.masks[static_cast<size_t>(l) * cells + i]) b(l) += kernel.values[i];
    }
    Eigen::VectorXd w = G.ldlt().solve(b);
    double energy = 0.0;
    for (int l = 0; l < L; ++l)
        energy += w(l) * area[static_cast<size_t>(l)];
    w /= energy;

    out.weights.resize(static_cast<size_t>(L));
    for (int l = 0; l < L; ++l)
        out.weights[static_cast<size_t>(l)] = static_cast<float>(w(l));
    double err2 = 0.0;
    for (size_t i = 0; i < cells; ++i) {
        double v = 0.0;
        for (int l = 0; l < L; ++l)
            if (out.masks[static_cast<size_t>(l) * cells + i]) v += out.weights[static_cast<size_t>(l)];
        const double e = v - kernel.values[i];
        err2 += e * e;
        out.max_abs_error = std::max(out.max_abs_error, std::abs(e));
    }
    out.frobenius_error = std::sqrt(err2);
    return out;
}

std::vector<int> strip_edges(int radius) {
    const int n = 2 * radius + 1;
    std::vector<int> edges;
    if (radius <= kRowSpansUpToRadius) {
        for (int y = 0; y <= n; ++y)
            edges.push_back(y);
        return edges;
    }
    // The upper half's boundaries at equal steps of the polar angle (distance from the top
    // (r + 1/2)(1 - cos theta)): single rows near the top, where a disk's width changes
    // fastest, tall strips across the middle; the lower half mirrors them, so the kernel
    // stays symmetric and its odd centre strip is centred on the receiver's row.
    const int half = (kStripCount - 1) / 2;
    edges.push_back(0);
    for (int j = 1; j <= half; ++j) {
        const double d = (radius + 0.5) * (1.0 - std::cos(M_PI * j / kStripCount));
        const int e = std::min(std::max(static_cast<int>(std::lround(d)), edges.back() + 1), radius);
        if (e > edges.back()) edges.push_back(e);
    }
    for (int j = static_cast<int>(edges.size()) - 1; j >= 0; --j)
        edges.push_back(n - edges[static_cast<size_t>(j)]);
    return edges;
}

namespace {

/// One layer's mask (n x n) as boxes over the strips between `edges`: per strip, the
/// columns covered in enough of its rows, in runs; each box's weight is scaled so the
/// strip keeps the layer's exact texel count (an open sky still gives V = 1 exactly, and the
/// kernel's energy is unchanged). Single-row strips are the exact row spans.
void append_strips(const std::vector<uint8_t>& mask, int n, const std::vector<int>& edges, float layer_weight,
                   SpanTable& t) {
    const int radius = n / 2;
    std::vector<int> cover(static_cast<size_t>(n));
    for (size_t s = 0; s + 1 < edges.size(); ++s) {
        const int y0 = edges[s], y1 = edges[s + 1] - 1, h = y1 - y0 + 1;
        std::fill(cover.begin(), cover.end(), 0);
        long texels = 0;
        for (int y = y0; y <= y1; ++y)
            for (int x = 0; x < n; ++x)
                cover[x] += mask[static_cast<size_t>(y) * n + x];
        for (int c : cover)
            texels += c;
        if (texels == 0) continue;
        // The columns covered in at least `cut` of the strip's rows, with the cut whose boxes
        // come closest to the strip's texel count (a disk's strip then has its mean width).
        int cut = 1;
        long best_gap = -1;
        for (int c = 1; c <= h; ++c) {
            long area = 0;
            for (int k : cover)
                area += k >= c ? h : 0;
            const long gap = area > 0 ? std::abs(area - texels) : -1;
            if (gap >= 0 && (best_gap < 0 || gap < best_gap)) best_gap = gap, cut = c;
        }
        long box_texels = 0;
        const size_t first = t.weights.size();
        for (int x = 0; x < n;) {
            if (cover[x] < cut) {
                ++x;
                continue;
            }
            const int x0 = x;
            while (x < n && cover[x] >= cut)
                ++x;
            t.spans.insert(t.spans.end(), {y0 - radius, x0 - radius, x - 1 - radius, y1 - radius});
            t.weights.push_back(0.0f);
            box_texels += static_cast<long>(x - x0) * h;
        }
        const float scale = static_cast<float>(static_cast<double>(texels) / static_cast<double>(box_texels));
        for (size_t i = first; i < t.weights.size(); ++i)
            t.weights[i] = layer_weight * scale;
    }
}

} // namespace

SpanTable build_span_table(const Shape& shape, int max_radius, int levels) {
    if (max_radius < 0 || max_radius > 1024)
        throw InputError("max_radius: must be in [0, 1024] texels, got " + std::to_string(max_radius));
    require_levels(levels);
    SpanTable t;
    t.max_radius = max_radius;
    t.levels = levels;
    t.offsets.push_back(0);
    for (int r = 0; r <= max_radius; ++r) {
        const KernelImage k = shape.rasterize_texels(r);
        // A binary shape is exact as one thresholded layer once its edge is a small share
        // of its area; small kernels keep graded layers for the anti-aliased edge.
        const int layer_count = shape.binary() && r >= kGradedEdgeBelowRadius ? 1 : levels;
        const IsoLayers layers = iso_layers(k, layer_count);
        const size_t cells = k.values.size();
        const std::vector<int> edges = strip_edges(r);
        for (int l = 0; l < layers.levels; ++l) {
            const std::vector<uint8_t> mask(layers.masks.begin() + static_cast<long>(l * cells),
                                            layers.masks.begin() + static_cast<long>((l + 1) * cells));
            append_strips(mask, k.n, edges, layers.weights[static_cast<size_t>(l)], t);
        }
        t.offsets.push_back(static_cast<int32_t>(t.weights.size()));
        t.max_abs_error.push_back(layers.max_abs_error);
    }
    return t;
}

} // namespace kmr::sun
