#include "komorebi/sun/spans.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "komorebi/base/error.hpp"

namespace kmr::sun {
namespace {

void require_odd(int n) {
    if (n < 1 || n % 2 == 0)
        throw InputError("kernel size n: must be odd and >= 1 for row spans, got " +
                         std::to_string(n));
}

void require_levels(int levels) {
    if (levels < 1 || levels > 64)
        throw InputError("levels: must be in [1, 64], got " + std::to_string(levels));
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
            if (!row[x]) { ++x; continue; }
            const int x0 = x;
            while (x < n && row[x]) ++x;
            out.spans.insert(out.spans.end(), {y - out.radius, x0 - out.radius, x - 1 - out.radius});
            out.texel_count += x - x0;
        }
    }
    return out;
}

RowSpans row_spans(const KernelImage& kernel, double threshold) {
    require_odd(kernel.n);
    if (!(threshold > 0.0 && threshold <= 1.0))
        throw InputError("threshold: must be in (0, 1] of the peak weight, got " +
                         std::to_string(threshold));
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
        for (size_t i = 0; i < cells; ++i) count += m[i] = kernel.values[i] >= cut ? 1 : 0;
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
        for (int m = 0; m < L; ++m) G(l, m) = area[static_cast<size_t>(std::max(l, m))];
        for (size_t i = 0; i < cells; ++i)
            if (out.masks[static_cast<size_t>(l) * cells + i]) b(l) += kernel.values[i];
    }
    Eigen::VectorXd w = G.ldlt().solve(b);
    double energy = 0.0;
    for (int l = 0; l < L; ++l) energy += w(l) * area[static_cast<size_t>(l)];
    w /= energy;

    out.weights.resize(static_cast<size_t>(L));
    for (int l = 0; l < L; ++l) out.weights[static_cast<size_t>(l)] = static_cast<float>(w(l));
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

SpanTable build_span_table(const Shape& shape, int max_radius, int levels) {
    if (max_radius < 0 || max_radius > 1024)
        throw InputError("max_radius: must be in [0, 1024] texels, got " +
                         std::to_string(max_radius));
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
        for (int l = 0; l < layers.levels; ++l) {
            const std::vector<uint8_t> mask(layers.masks.begin() + static_cast<long>(l * cells),
                                            layers.masks.begin() + static_cast<long>((l + 1) * cells));
            const RowSpans rs = row_spans(mask, k.n);
            for (size_t i = 0; i < rs.count(); ++i) {
                t.spans.insert(t.spans.end(), {rs.spans[3 * i], rs.spans[3 * i + 1], rs.spans[3 * i + 2], l});
                t.weights.push_back(layers.weights[static_cast<size_t>(l)]);
            }
        }
        t.offsets.push_back(static_cast<int32_t>(t.weights.size()));
        t.max_abs_error.push_back(layers.max_abs_error);
    }
    return t;
}

} // namespace kmr::sun
