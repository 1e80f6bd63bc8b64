#pragma once
// A view's per-pixel V against the Embree reference at each pixel's own world position:
// rendering the view through HeadlessRenderer and comparing the pixels a test selects.
// Shared by the receiver tests (view_visibility_test, off_ground_methods_test).

#include "casters/wind_pose.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/sun/frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

namespace kmr::test {

/// A view's V and the world position each pixel sees.
struct ViewPixels {
    uint32_t width = 0, height = 0;
    std::vector<float> v;
    std::vector<float> xyza; ///< x, y, z, A per pixel
    ViewFrame frame;         ///< what each level ran (handles no longer valid)
    bool surface(size_t i) const { return xyza[4 * i + 3] > 0.5f; }
    glm::dvec3 position(size_t i) const { return {xyza[4 * i], xyza[4 * i + 1], xyza[4 * i + 2]}; }
};

struct ViewSetup {
    Camera camera;
    /// The view's size decides the cascades' texels (the pixel footprint they serve), so
    /// tests render at 1280 x 720 and compare a subset of the pixels.
    uint32_t width = 1280, height = 720;
    double elevation = 60, azimuth = 180;
    glm::dvec3 origin{0.0};
    CascadeOptions cascades;
    KernelMethod method = KernelMethod::Auto;
    std::optional<Camera> cascade_camera; ///< HeadlessRequest::cascade_camera
    /// The frame's wind; the reference poses the casters with it (posed_in_wind), so a wind
    /// frame is graded against the truth at its own time.
    WindGpu wind;
};

inline ViewPixels render_view(HeadlessRenderer& renderer, const ViewSetup& setup) {
    HeadlessRequest r;
    r.settings.sun_elevation_deg = setup.elevation;
    r.settings.sun_azimuth_deg = setup.azimuth;
    r.settings.method = setup.method;
    r.view_width = setup.width;
    r.view_height = setup.height;
    r.view_visibility = true;
    r.view_picture = false;
    r.camera = setup.camera;
    r.cascades = setup.cascades;
    r.cascade_camera = setup.cascade_camera;
    r.settings.wind = setup.wind;
    const HeadlessResult result = renderer.run(r);
    return {setup.width, setup.height, result.view_visibility.values, result.view_positions, result.view};
}

inline ViewPixels render_view(const vk::Context& ctx, const scene::Scene& s, const ViewSetup& setup) {
    HeadlessRenderer renderer(ctx, s, sun::Shape::disk(), setup.origin);
    return render_view(renderer, setup);
}

/// Root-mean-square difference from the reference over the surface pixels `select` keeps
/// (the reference starts its rays 2 mm toward the sun, off the receiver's own surface), the
/// sun's shape `truth_shape` (the disk the views render with, unless a test asks otherwise).
/// The reference is the mean of two independent estimates (seeds 1 and 2); their
/// difference measures its own sampling noise, which `rmse` has taken out.
struct Comparison {
    double rmse = 0;     ///< against the reference, its sampling noise removed
    double raw_rmse = 0; ///< against the reference as it is
    double noise = 0;    ///< the reference's own sampling noise (rms)
    double mean = 0, mean_ref = 0;
    size_t pixels = 0;
};
inline Comparison compare_with_reference(const scene::Scene& s, const ViewPixels& view, const ViewSetup& setup,
                                         const std::function<bool(const glm::dvec3&)>& select, double near = 0.0,
                                         double far = 0.0 /* 0: level 0's reach */, uint32_t stride = 5,
                                         const sun::Shape& truth_shape = sun::Shape::disk()) {
    if (far <= 0.0) far = setup.cascades.first_distance;
    const sun::SunFrame sun = sun::make_sun_frame(setup.elevation, setup.azimuth);
    const reference::ReferenceScene ref(posed_in_wind(s, setup.wind, setup.origin));
    reference::Options first, second;
    first.samples = second.samples = 256;
    second.seed = 2;
    Comparison c;
    double err2 = 0, split2 = 0;
    for (size_t i = 0; i < view.v.size(); ++i) { // every stride-th pixel of every stride-th row
        if ((i % view.width) % stride != 0 || (i / view.width) % stride != 0 || !view.surface(i)) continue;
        const glm::dvec3 p = view.position(i);
        const double distance = glm::length(p - setup.camera.position);
        if (distance < near || distance > far || !select(p)) continue;
        const glm::dvec3 from = p + 2e-3 * sun.L;
        const double a = ref.visibility(from, truth_shape, sun, first, i);
        const double b = ref.visibility(from, truth_shape, sun, second, i);
        const double truth = 0.5 * (a + b);
        err2 += (view.v[i] - truth) * (view.v[i] - truth);
        split2 += (a - b) * (a - b);
        c.mean += view.v[i];
        c.mean_ref += truth;
        ++c.pixels;
    }
    if (c.pixels) {
        const double n = double(c.pixels);
        // Var(a - b) = 2 sigma^2, and the mean of the two has variance sigma^2 / 2.
        const double noise2 = split2 / n / 4.0;
        c.raw_rmse = std::sqrt(err2 / n);
        c.noise = std::sqrt(noise2);
        c.rmse = std::sqrt(std::max(0.0, err2 / n - noise2));
        c.mean /= n;
        c.mean_ref /= n;
    }
    return c;
}

inline void print(const char* what, const Comparison& c) {
    std::printf("[ measured ] %s: rmse %.4f (%.4f before taking out the reference's noise of %.4f) over %zu pixels "
                "in the band, mean V %.3f vs reference %.3f\n",
                what, c.rmse, c.raw_rmse, c.noise, c.pixels, c.mean, c.mean_ref);
}

} // namespace kmr::test
