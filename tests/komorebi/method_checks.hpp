#pragma once
// Shared by separable_test.cpp and layered_test.cpp: ground maps with the methods' own
// parameters (rank, slabs), the pinhole-spot and energy measurements of pinhole_test.cpp,
// and image differences.

#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::test {

/// The methods' parameters that GroundRequest does not carry.
struct MethodParams {
    SeparableOptions separable;
    int layers = 4;
    JointOptions joint;
};

/// render_ground with `p` applied.
inline FloatImage render_method(const vk::Context& ctx, const scene::Scene& scene, const GroundRequest& q,
                                const MethodParams& p, DappledFrame* frame_out = nullptr) {
    const sun::Shape shape = sun::Shape::create(q.shape);
    const glm::dvec3 origin(std::round(0.5 * (q.rect.x0 + q.rect.x1)), 0.0, std::round(0.5 * (q.rect.z0 + q.rect.z1)));
    HeadlessRenderer renderer(ctx, scene, shape, origin);
    HeadlessRequest r;
    r.settings.sun_elevation_deg = q.elevation;
    r.settings.sun_azimuth_deg = q.azimuth;
    r.settings.method = q.method;
    r.settings.separable = p.separable;
    r.settings.layers = p.layers;
    r.settings.joint = p.joint;
    r.settings.receivers = q.rect;
    r.settings.ground_texel = std::min(q.rect.width() / q.width, q.rect.depth() / q.height);
    r.settings.sun_map_size = q.sun_map_size;
    r.ground_width = q.width;
    r.ground_height = q.height;
    HeadlessResult result = renderer.run(r);
    if (frame_out) *frame_out = result.last_frame;
    return result.ground;
}

/// Sun-map texels whose ray passes through a centred square hole of side `hole` at
/// `height`: the open area the rasterized map really holds.
inline int open_texels(const LightSpace& ls, double hole, double height) {
    int n = 0;
    for (uint32_t j = 0; j < ls.height; ++j)
        for (uint32_t i = 0; i < ls.width; ++i) {
            const double a = ls.a0 + (i + 0.5) * ls.texel, b = ls.b0 - (j + 0.5) * ls.texel;
            const double d = (height - (ls.origin.y + a * ls.R.y + b * ls.U.y)) / ls.L.y;
            const glm::dvec3 p = ls.to_world(a, b, d);
            if (std::abs(p.x) < hole / 2 && std::abs(p.z) < hole / 2) ++n;
        }
    return n;
}

/// What the pinhole-spot check measures against the ellipse of docs/design.md#spot-on-flat-ground.
struct SpotCheck {
    sun::SpotPrediction predicted;
    glm::dvec2 centroid{0.0};
    double semi_across = 0, semi_along = 0, axis_correlation = 0;
    double texel = 0;        ///< ground pixel, the tolerance
    double energy_ratio = 0; ///< energy / the open area the sun map holds
};

/// A 4 mm square hole in a plate 2 m up: renders the spot with `method` and measures it
/// as pinhole_test.cpp does (second moments less the hole's own hole^2 / 12).
inline SpotCheck measure_pinhole_spot(const vk::Context& ctx, double elevation, double azimuth, KernelMethod method,
                                      const MethodParams& params) {
    constexpr double kHeight = 2.0, kHole = 0.004;
    const sun::SunFrame sun = sun::make_sun_frame(elevation, azimuth);
    SpotCheck c;
    c.predicted = sun::predict_spot(sun, {0, kHeight, 0});
    const scene::Scene plate =
        scene::pinhole_plate(float(kHeight), 0.6f, {scene::HoleShape::Square, float(kHole), 0, 0});
    const double reach = 2.5 * c.predicted.semi_along + kHole;
    GroundRequest q;
    q.elevation = elevation;
    q.azimuth = azimuth;
    q.rect = {c.predicted.centre.x - reach, c.predicted.centre.z - reach, c.predicted.centre.x + reach,
              c.predicted.centre.z + reach};
    q.width = q.height = 128;
    q.method = method;
    DappledFrame frame;
    const FloatImage v = render_method(ctx, plate, q, params, &frame);
    const SpotMoments m = moments(v, q.rect);
    c.texel = std::max(q.rect.width() / q.width, q.rect.depth() / q.height);
    c.centroid = m.centroid;
    const glm::dvec2 across(sun.R.x, sun.R.z), along(c.predicted.H.x, c.predicted.H.z);
    const double var_across = glm::dot(across, m.covariance * across);
    const double var_along = glm::dot(along, m.covariance * along);
    const double hole_var = kHole * kHole / 12;
    c.semi_across = 2 * std::sqrt(std::max(var_across - hole_var, 0.0));
    c.semi_along = 2 * std::sqrt(std::max(var_along - hole_var, 0.0));
    c.axis_correlation = glm::dot(across, m.covariance * along) / std::sqrt(var_across * var_along);
    const double open = open_texels(frame.ls, kHole, kHeight) * frame.ls.texel * frame.ls.texel / sun.L.y;
    c.energy_ratio = m.energy / open;
    return c;
}

/// Energy as pinhole_test.cpp's EnergyIsConserved: an 8 mm hole at 2 m, sun overhead,
/// the ground integral of V over the open area of the sun map.
inline double energy_ratio(const vk::Context& ctx, KernelMethod method, const MethodParams& params) {
    const scene::Scene plate = scene::pinhole_plate(2.0f, 0.6f, {scene::HoleShape::Square, 0.008f, 0, 0});
    GroundRequest q;
    q.rect = {-0.022, -0.022, 0.022, 0.022};
    q.width = q.height = 256;
    q.method = method;
    DappledFrame frame;
    const FloatImage v = render_method(ctx, plate, q, params, &frame);
    const double open = open_texels(frame.ls, 0.008, 2.0) * frame.ls.texel * frame.ls.texel;
    return moments(v, q.rect).energy / open;
}

/// Differences of two maps of the same size.
struct Difference {
    double rmse = 0, bias = 0, max_abs = 0;
};

inline Difference difference(const std::vector<float>& a, const std::vector<float>& b) {
    Difference e;
    for (size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        e.rmse += d * d;
        e.bias += d;
        e.max_abs = std::max(e.max_abs, std::abs(d));
    }
    e.rmse = std::sqrt(e.rmse / double(a.size()));
    e.bias /= double(a.size());
    return e;
}

} // namespace kmr::test
