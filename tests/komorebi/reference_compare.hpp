#pragma once
// GPU ground maps against the Embree reference on the same rectangle and pixel grid:
// RMSE, 99th-percentile |error|, mean bias, and the reference's own sampling noise
// (two seeds), so the GPU's error can be told apart from the yardstick's.

#include "ground_harness.hpp"
#include "komorebi/reference/reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace kmr::test {

/// Error statistics of a map against a reference map of the same size.
struct MapErrors {
    double rmse = 0; ///< sqrt(mean (gpu - ref)^2)
    double p99 = 0;  ///< 99th percentile of |gpu - ref|
    double bias = 0; ///< mean (gpu - ref)
    double max_abs = 0;
    /// RMSE with the reference's own noise taken out: E[(g - r)^2] = (g - V)^2 + var(r),
    /// so sqrt(max(0, rmse^2 - noise^2)) estimates the GPU's distance from the true V.
    double excess_rmse = 0;
};

inline MapErrors compare_maps(const std::vector<float>& gpu, const std::vector<float>& ref, double ref_noise = 0) {
    MapErrors e;
    std::vector<double> abs_err(gpu.size());
    for (size_t i = 0; i < gpu.size(); ++i) {
        const double d = double(gpu[i]) - ref[i];
        e.rmse += d * d;
        e.bias += d;
        abs_err[i] = std::abs(d);
        e.max_abs = std::max(e.max_abs, abs_err[i]);
    }
    e.rmse = std::sqrt(e.rmse / double(gpu.size()));
    e.bias /= double(gpu.size());
    std::sort(abs_err.begin(), abs_err.end());
    e.p99 = abs_err[std::min(abs_err.size() - 1, size_t(0.99 * double(abs_err.size())))];
    e.excess_rmse = std::sqrt(std::max(0.0, e.rmse * e.rmse - ref_noise * ref_noise));
    return e;
}

/// A reference map and an estimate of its per-pixel noise (RMS over the map).
struct ReferenceMap {
    std::vector<float> values; ///< seed 1
    double noise = 0;          ///< sqrt(mean var(r)) from the difference of two seeds
    double peak = 0;
    double mean = 0;
};

/// Embree ground truth on `q`'s rectangle and grid (same pixel centres as the GPU map),
/// `samples` stratified sun directions per pixel, twice with different seeds to measure
/// its noise: var(r) = E[(r1 - r2)^2] / 2.
inline ReferenceMap reference_map(const reference::ReferenceScene& rs, const GroundRequest& q, int samples) {
    const sun::Shape shape = sun::Shape::create(q.shape);
    const sun::SunFrame frame = sun::make_sun_frame(q.elevation, q.azimuth);
    const reference::GroundRect rect{q.rect.x0, q.rect.z0, q.rect.x1, q.rect.z1, int(q.width), int(q.height)};
    reference::Options o;
    o.samples = samples;
    ReferenceMap r;
    r.values = reference::ground_visibility(rs, shape, frame, rect, o);
    o.seed = 2;
    const std::vector<float> second = reference::ground_visibility(rs, shape, frame, rect, o);
    double d2 = 0;
    for (size_t i = 0; i < second.size(); ++i) {
        const double d = double(r.values[i]) - second[i];
        d2 += d * d;
        r.peak = std::max(r.peak, 0.5 * (double(r.values[i]) + second[i]));
        r.mean += r.values[i];
    }
    r.noise = std::sqrt(d2 / double(second.size()) / 2);
    r.mean /= double(second.size());
    return r;
}

/// One "[ measured ]" line a report can quote.
inline void print_measured(const std::string& label, const MapErrors& e, const ReferenceMap& ref) {
    std::printf("[ measured ] %s: rmse %.5f (%.2f%% of peak %.3f), excess rmse %.5f (%.2f%% of peak), "
                "p99 %.4f, bias %+.5f, max %.3f, ref noise %.5f, ref mean %.4f\n",
                label.c_str(), e.rmse, 100 * e.rmse / ref.peak, ref.peak, e.excess_rmse, 100 * e.excess_rmse / ref.peak,
                e.p99, e.bias, e.max_abs, ref.noise, ref.mean);
    std::fflush(stdout);
}

} // namespace kmr::test
