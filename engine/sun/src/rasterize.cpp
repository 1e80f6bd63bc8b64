// Shape -> normalised kernel grids (Shape::rasterize*).
#include "komorebi/base/error.hpp"
#include "komorebi/sun/shape.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr::sun {

KernelImage Shape::rasterize(int n, int supersample) const {
    if (n < 1) throw InputError("kernel size n: must be >= 1, got " + std::to_string(n));
    return rasterize_region(n, 2.0 * half_ / n, supersample);
}

KernelImage Shape::rasterize_texels(double radius_texels, int supersample) const {
    if (!std::isfinite(radius_texels) || radius_texels < 0.0)
        throw InputError("kernel radius: must be finite and >= 0 texels, got " + std::to_string(radius_texels));
    const int r = std::max(0, static_cast<int>(std::ceil(radius_texels - 0.5)));
    // A zero radius is a hard shadow: a single texel holding everything.
    const double cell = radius_texels > 0.0 ? half_ / radius_texels : 2.0 * half_;
    return rasterize_region(2 * r + 1, cell, supersample);
}

KernelImage Shape::rasterize_region(int n, double cell, int supersample) const {
    if (supersample < 1) throw InputError("supersample: must be >= 1, got " + std::to_string(supersample));
    KernelImage k;
    k.n = n;
    k.cell = cell;
    k.values.assign(static_cast<size_t>(n) * n, 0.0);
    const double sub = cell / supersample;
    double total = 0.0;
    for (int row = 0; row < n; ++row) {
        for (int col = 0; col < n; ++col) {
            const double r0 = k.cell_dr(col) - 0.5 * cell;
            const double u0 = k.cell_du(row) + 0.5 * cell;
            double acc = 0.0;
            for (int sy = 0; sy < supersample; ++sy)
                for (int sx = 0; sx < supersample; ++sx)
                    acc += radiance(r0 + (sx + 0.5) * sub, u0 - (sy + 0.5) * sub);
            k.values[static_cast<size_t>(row) * n + col] = acc;
            total += acc;
        }
    }
    k.weights.assign(k.values.size(), 0.0f);
    if (!(total > 0.0)) return k; // fully eclipsed: zero weight, V = 0

    size_t peak = 0;
    for (size_t i = 0; i < k.values.size(); ++i) {
        k.values[i] /= total;
        k.weights[i] = static_cast<float>(k.values[i]);
        if (k.values[i] > k.values[peak]) peak = i;
    }
    // Fold the float rounding residual into the peak so the uploaded weights sum to 1 as
    // closely as float allows; weight_sum records what they really sum to.
    double fsum = 0.0;
    for (float w : k.weights)
        fsum += w;
    k.weights[peak] = static_cast<float>(k.weights[peak] + (1.0 - fsum));
    k.weight_sum = 0.0;
    for (float w : k.weights)
        k.weight_sum += w;
    return k;
}

} // namespace kmr::sun
