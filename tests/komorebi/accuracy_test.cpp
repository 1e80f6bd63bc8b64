// Accuracy of the GPU ground map (methods brute, sat, auto) against the Embree reference
// on the same rectangle and pixel grid: V(p) = the share of the sun's shape seen from p
// (docs/design.md#visibility). Scenes: a pinhole plate framing one spot (high, low and
// eclipsed suns), two plates 3 m apart (occluders not at one depth), a small procedural
// tree. Suns are ones the methods were not tuned on. Every number is printed with a
// "[ measured ]" prefix.
//
// The reference's own noise is measured from a second seed and reported, and "excess
// rmse" removes it (reference_compare.hpp). Also here: a low sun stays as sharp as a high
// one, sun-direction edge cases (azimuth wrap, the zenith, a grazing sun), and kernels
// wider than the SAT's 127-texel tables.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "method_checks.hpp"
#include "reference_compare.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

// Stratified sun directions per reference pixel: 576 for the tree (the slow scene, 4-8 s a
// pair of maps; 144 left noise of 0.012-0.016 RMS, more than half the 0.02 target); the
// plates are cheap for Embree (~0.1 s a map), so they use 1024 and the reference's noise
// stays well below the 2 %-of-peak target instead of dominating the RMSE.
constexpr int kTreeSamples = 576;
constexpr int kPlateSamples = 1024;
constexpr double kTanAlpha = 4.653e-3;

struct Sun {
    double elevation, azimuth;
};

std::string sun_label(const Sun& s) {
    return "e" + std::to_string(int(s.elevation)) + " a" + std::to_string(int(s.azimuth));
}

sun::ShapeDesc crescent() {
    sun::ShapeDesc d;
    d.kind = sun::ShapeKind::Eclipse;
    d.moon_dx_deg = 0.12;
    d.moon_dy_deg = 0.05;
    return d;
}

/// A square crop of `reach` metres each way around `centre` (x, z).
GroundRect square(const glm::dvec3& centre, double reach) {
    return {centre.x - reach, centre.z - reach, centre.x + reach, centre.z + reach};
}

/// The reference map of `q` (two seeds), timed.
test::ReferenceMap reference_for(const scene::Scene& scene, const test::GroundRequest& q, const std::string& label,
                                 int samples = kPlateSamples) {
    const auto t0 = std::chrono::steady_clock::now();
    const reference::ReferenceScene rs(scene);
    test::ReferenceMap ref = test::reference_map(rs, q, samples);
    std::printf("[ info ] %s: reference %.2f s for 2 seeds\n", label.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return ref;
}

/// Measures `methods` (brute, sat, auto) against the reference map. Returns the errors per method.
std::vector<test::MapErrors> measure(const vk::Context& ctx, const scene::Scene& scene, test::GroundRequest q,
                                     const test::ReferenceMap& ref, const std::string& label,
                                     std::vector<KernelMethod> methods = {KernelMethod::Brute, KernelMethod::Sat,
                                                                          KernelMethod::Auto}) {
    std::vector<test::MapErrors> out;
    for (KernelMethod m : methods) {
        q.method = m;
        DappledFrame frame;
        const FloatImage v = test::render_ground(ctx, scene, q, &frame);
        out.push_back(test::compare_maps(v.values, ref.values, ref.noise));
        test::print_measured(label + " " + kernel_method_name(m) + " (ran " + kernel_method_name(frame.method) +
                                 ", max r " + std::to_string(int(std::lround(frame.ls.max_kernel_radius_texels))) +
                                 " tx)",
                             out.back(), ref);
    }
    return out;
}

/// layered with the joint integral off (V = prod V_k everywhere), for comparison.
test::MapErrors measure_product(const vk::Context& ctx, const scene::Scene& scene, test::GroundRequest q,
                                const test::ReferenceMap& ref, const std::string& label) {
    q.method = KernelMethod::Layered;
    test::MethodParams p;
    p.joint.enabled = false;
    const FloatImage v = test::render_method(ctx, scene, q, p);
    const test::MapErrors e = test::compare_maps(v.values, ref.values, ref.noise);
    test::print_measured(label + " layered, product of slabs only", e, ref);
    return e;
}

} // namespace

// (a) One spot through a round hole of the sun image's radius (h = 2 m), cropped to frame
// the spot. Target: RMSE <= 2 % of the spot's peak for every method (raw, and with the
// reference's own noise removed); |bias| <= 0.5 % of the peak.
struct PinholeCase {
    Sun sun;
    bool eclipse;
};

class PinholeAccuracy : public GpuTest, public ::testing::WithParamInterface<PinholeCase> {};

TEST_P(PinholeAccuracy, WithinTwoPercentOfThePeak) {
    const PinholeCase c = GetParam();
    constexpr double h = 2.0;
    const sun::SunFrame frame = sun::make_sun_frame(c.sun.elevation, c.sun.azimuth);
    const sun::SpotPrediction spot = sun::predict_spot(frame, {0, h, 0});
    const double hole = spot.t * kTanAlpha; // diameter = the sun image's radius
    const scene::Scene plate = scene::pinhole_plate(float(h), 1.0f, {scene::HoleShape::Circle, float(hole), 0, 0});
    test::GroundRequest q;
    q.shape = c.eclipse ? crescent() : sun::ShapeDesc{};
    q.elevation = c.sun.elevation;
    q.azimuth = c.sun.azimuth;
    q.rect = square(spot.centre, 1.25 * (spot.semi_along + hole / 2));
    q.width = q.height = 96;
    const std::string label = "pinhole " + sun_label(c.sun) + (c.eclipse ? " crescent" : " disk");
    const test::ReferenceMap ref = reference_for(plate, q, label);
    // brute's O(r^2) gather is left out below 30 degrees (r ~ 40 texels on a larger map: slow).
    std::vector<KernelMethod> methods{KernelMethod::Sat, KernelMethod::Auto};
    if (c.sun.elevation >= 30) methods.push_back(KernelMethod::Brute);
    for (const test::MapErrors& e : measure(*ctx, plate, q, ref, label, methods)) {
        EXPECT_LE(e.rmse, 0.02 * ref.peak) << label;
        EXPECT_LE(e.excess_rmse, 0.02 * ref.peak) << label;
        EXPECT_LE(std::abs(e.bias), 0.005 * ref.peak) << label;
    }
}

INSTANTIATE_TEST_SUITE_P(Suns, PinholeAccuracy,
                         ::testing::Values(PinholeCase{{90, 137}, false}, PinholeCase{{58, 137}, false},
                                           PinholeCase{{27, 251}, false}, PinholeCase{{15, 251}, false},
                                           PinholeCase{{58, 251}, true}, PinholeCase{{15, 137}, true}),
                         [](const ::testing::TestParamInfo<PinholeCase>& p) {
                             return "e" + std::to_string(int(p.param.sun.elevation)) + "_a" +
                                    std::to_string(int(p.param.sun.azimuth)) +
                                    (p.param.eclipse ? "_crescent" : "_disk");
                         });

// (b) Two plates 3 m apart (1.5 m and 4.5 m): light passes a lower hole of 2.5 cm / sin e
// and an upper one of 6 cm / sin e set 1 cm off the lower hole's ray toward the sun (both
// wider than the sun's image there: leaf-shaped light with penumbrae of two widths). Each
// receiver's occluders lie at two depths, so the single-depth convolution is an estimate.
// Target (auto): RMSE <= 0.02, |bias| <= 0.003.
class StackedAccuracy : public GpuTest, public ::testing::WithParamInterface<Sun> {};

TEST_P(StackedAccuracy, AutoAgainstTargets) {
    const Sun sun = GetParam();
    const sun::SunFrame frame = sun::make_sun_frame(sun.elevation, sun.azimuth);
    const double sin_e = frame.L.y;
    const glm::dvec2 toward(frame.L.x / sin_e, frame.L.z / sin_e); // horizontal run per metre of rise
    const glm::dvec2 upper = 3.0 * toward + 0.01 * glm::dvec2(frame.R.x, frame.R.z);
    const float half = float(glm::length(upper) + 1.0);
    const scene::Scene plates =
        scene::stacked_plates(1.5f, 4.5f, {scene::HoleShape::Circle, float(0.025 / sin_e), 0, 0},
                              {scene::HoleShape::Circle, float(0.06 / sin_e), float(upper.x), float(upper.y)}, half);
    test::GroundRequest q;
    q.elevation = sun.elevation;
    q.azimuth = sun.azimuth;
    const glm::dvec2 centre = -1.5 * toward;
    q.rect = square({centre.x, 0, centre.y}, 1.3 * (0.0125 / sin_e + 0.007 / (sin_e * sin_e)) + 0.01);
    q.width = q.height = 96;
    const std::string label = "stacked " + sun_label(sun);
    const test::ReferenceMap ref = reference_for(plates, q, label);
    ASSERT_GT(ref.peak, 0.5) << "the crop must frame the light through both holes";
    // auto is e[0]; brute's O(r^2) gather is left out below 30 degrees (r ~ 90 texels: slow).
    std::vector<KernelMethod> methods{KernelMethod::Auto, KernelMethod::Sat, KernelMethod::Layered};
    if (sun.elevation >= 30) methods.push_back(KernelMethod::Brute);
    const std::vector<test::MapErrors> e = measure(*ctx, plates, q, ref, label, methods);
    const test::MapErrors product = measure_product(*ctx, plates, q, ref, label);
    // auto runs layered here (the plates' kernels differ by 40-90 texels): both holes get
    // their own penumbra, and where both plates are partial over a receiver's kernel the
    // joint integral follows the overlap of the two holes as it shifts with the direction
    // (3 m x delta, up to 1.4 cm). Measured: RMSE 0.0028-0.0034, bias -0.0005..0.
    EXPECT_LE(e[0].rmse, 0.02) << label << " auto";
    EXPECT_LE(std::abs(e[0].bias), 0.003) << label << " auto";
    // One mean depth (sat, brute: RMSE 0.040-0.058, bias +0.005..+0.007) lets through the
    // light-space overlap of the holes, too bright; the product of slabs alone (RMSE
    // 0.032-0.045, bias -0.011..-0.019) treats the two holes as independent, too dark.
    EXPECT_GT(e[1].rmse, 5 * e[0].rmse) << label << " sat";
    EXPECT_LT(product.bias, -0.005) << label << " the product of slabs alone darkens";
}

INSTANTIATE_TEST_SUITE_P(Suns, StackedAccuracy, ::testing::Values(Sun{58, 137}, Sun{27, 251}, Sun{44, 200}),
                         [](const ::testing::TestParamInfo<Sun>& p) {
                             return "e" + std::to_string(int(p.param.elevation)) + "_a" +
                                    std::to_string(int(p.param.azimuth));
                         });

// (c) A small procedural tree (4.5 m, 2500 leaf cards, alpha-MASK leaves) so Embree stays
// fast; a 0.5 m crop in the middle of its shadow. Target (auto): RMSE <= 0.02, |bias| <= 0.003.
// The reference's own noise (~0.005 RMS at 576 samples) is reported; the excess RMSE removes it.
scene::TreeParams small_tree() {
    scene::TreeParams p;
    p.name = "small";
    p.height = 4.5f;
    p.crown_base = 1.8f;
    p.crown_radius = 1.2f;
    p.primary_branches = 8;
    p.children = 2;
    p.depth = 2;
    p.leaves = 2500;
    p.leaf_min = 0.04f;
    p.leaf_max = 0.07f;
    p.leaf_shape = scene::LeafShape::Ovate;
    return p;
}

class TreeAccuracy : public GpuTest, public ::testing::WithParamInterface<Sun> {};

TEST_P(TreeAccuracy, AutoAgainstTargets) {
    const Sun sun = GetParam();
    const scene::TreeParams params = small_tree();
    const scene::Scene tree = scene::procedural_tree(params, 5);
    const sun::SunFrame frame = sun::make_sun_frame(sun.elevation, sun.azimuth);
    const double crown_mid = 0.5 * (params.crown_base + params.height);
    const glm::dvec3 shadow = sun::predict_spot(frame, {0, crown_mid, 0}).centre;
    test::GroundRequest q;
    q.elevation = sun.elevation;
    q.azimuth = sun.azimuth;
    q.rect = square(shadow, 0.25);
    q.width = q.height = 96;
    const std::string label = "tree " + sun_label(sun);
    const test::ReferenceMap ref = reference_for(tree, q, label, kTreeSamples);
    ASSERT_GT(ref.mean, 0.03) << "the crop must hold sun spots";
    ASSERT_LT(ref.mean, 0.7) << "the crop must lie in the tree's shadow";
    const std::vector<test::MapErrors> e = measure(*ctx, tree, q, ref, label);
    measure_product(*ctx, tree, q, ref, label);
    // Diagnostic: the same with a sun map twice as fine, to tell resolution from method.
    DappledFrame frame_auto;
    test::render_ground(*ctx, tree, q, &frame_auto);
    EXPECT_EQ(frame_auto.method, KernelMethod::Layered) << frame_auto.method_reason;
    // auto's sun map for a small crop keeps kernels of at least 10 texels (at most 2x finer).
    EXPECT_GE(frame_auto.ls.max_kernel_radius_texels, 9.9);
    q.sun_map_size = 2 * std::max(frame_auto.ls.width, frame_auto.ls.height);
    const FloatImage fine = test::render_ground(*ctx, tree, q);
    test::print_measured(label + " auto, sun map x2 (" + std::to_string(q.sun_map_size) + ")",
                         test::compare_maps(fine.values, ref.values, ref.noise), ref);
    // auto runs layered (the crown's kernels differ by 3-5 texels) with the joint integral
    // where leaves in two slabs overlap a receiver's kernel, and refines the sun map of a
    // crop whose kernels are under 10 texels (e58: 6 -> 10). Measured against the
    // 576-sample reference (own noise 0.004-0.006): RMSE 0.013 (e58), 0.010 (e27), 0.015
    // (e41, a sun not tuned on), |bias| <= 0.001. Against the same reference sat gives
    // 0.027 (e58), 0.016 (e27), 0.019 (e41), the product of slabs alone 0.032-0.038.
    EXPECT_LE(std::abs(e[2].bias), 0.003) << label << " auto";
    EXPECT_LE(e[2].rmse, 0.02) << label << " auto";
}

INSTANTIATE_TEST_SUITE_P(Suns, TreeAccuracy, ::testing::Values(Sun{58, 137}, Sun{27, 251}, Sun{41, 63}),
                         [](const ::testing::TestParamInfo<Sun>& p) {
                             return "e" + std::to_string(int(p.param.elevation)) + "_a" +
                                    std::to_string(int(p.param.azimuth));
                         });

// (d) The whole small tree at a coarse ground map, at automatic resolution: 3 m on a side in
// 128 pixels (2.3 cm), about the widest sun image's radius (2.5 cm from the crown's top). A
// sun map at the ground's texel (2 cm) left kernels of 1.2 texels and RMSE 0.087 (~0.085 / r,
// LevelLimits::kGroundMapKernelTexels); the fit resolves the sun images to 8 texels instead:
// measured RMSE 0.010, bias -0.00004.
TEST_F(GpuTest, AWholeTreeAtACoarseGroundMapIsAccurate) {
    const Sun sun{58, 137};
    const scene::TreeParams params = small_tree();
    const scene::Scene tree = scene::procedural_tree(params, 5);
    const sun::SunFrame frame = sun::make_sun_frame(sun.elevation, sun.azimuth);
    test::GroundRequest q;
    q.elevation = sun.elevation;
    q.azimuth = sun.azimuth;
    q.rect = square(sun::predict_spot(frame, {0, 0.5 * (params.crown_base + params.height), 0}).centre, 1.5);
    q.width = q.height = 128;
    const std::string label = "whole tree at 128 px " + sun_label(sun);
    const test::ReferenceMap ref = reference_for(tree, q, label, kTreeSamples);
    const std::vector<test::MapErrors> e = measure(*ctx, tree, q, ref, label, {KernelMethod::Auto});
    DappledFrame frame_auto;
    test::render_ground(*ctx, tree, q, &frame_auto);
    EXPECT_GE(frame_auto.ls.max_kernel_radius_texels, 7.9);
    EXPECT_FALSE(frame_auto.ls.capped);
    EXPECT_LE(std::abs(e[0].bias), 0.003) << label;
    EXPECT_LE(e[0].rmse, 0.02) << label;
}

// 2. Low sun stays sharp. A sun due south (the spot's axes are x and z) and a rectangular
// hole similar to the spot (t tan(alpha) across, t tan(alpha) / sin e along): the exact
// map, on a rectangle framing the spot with the same pixel count, is then the same at
// every elevation, so any growth of the error at 15 degrees is the method's.
scene::Scene rect_hole_plate(double h, double hx, double hz, double half) {
    scene::Scene s;
    s.materials.push_back({});
    auto quad = [&](double x0, double z0, double x1, double z1) {
        scene::Mesh m;
        m.name = "plate";
        const float y = float(h);
        m.positions = {
            {float(x0), y, float(z0)}, {float(x1), y, float(z0)}, {float(x1), y, float(z1)}, {float(x0), y, float(z1)}};
        m.indices = {0, 2, 1, 0, 3, 2}; // facing up
        s.meshes.push_back(m);
    };
    quad(-half, -half, -hx / 2, half);
    quad(hx / 2, -half, half, half);
    quad(-hx / 2, -half, hx / 2, -hz / 2);
    quad(-hx / 2, hz / 2, hx / 2, half);
    return s;
}

TEST_F(GpuTest, LowSunIsAsSharpAsHighSun) {
    constexpr double h = 2.0;
    double rmse[2] = {0, 0};
    int k = 0;
    for (double e : {90.0, 15.0}) {
        const sun::SunFrame frame = sun::make_sun_frame(e, 180);
        const sun::SpotPrediction spot = sun::predict_spot(frame, {0, h, 0});
        const double hx = spot.semi_across, hz = spot.semi_along;
        const scene::Scene plate = rect_hole_plate(h, hx, hz, 1.0);
        test::GroundRequest q;
        q.elevation = e;
        q.azimuth = 180;
        const double rx = 1.25 * (spot.semi_across + hx / 2), rz = 1.25 * (spot.semi_along + hz / 2);
        q.rect = {spot.centre.x - rx, spot.centre.z - rz, spot.centre.x + rx, spot.centre.z + rz};
        q.width = q.height = 96;
        const std::string label = "similar spot e" + std::to_string(int(e)) + " a180";
        const test::ReferenceMap ref = reference_for(plate, q, label);
        // Not brute: its O(r^2) gather at r ~ 100 texels takes minutes on lavapipe.
        const std::vector<test::MapErrors> errors =
            measure(*ctx, plate, q, ref, label, {KernelMethod::Sat, KernelMethod::Auto});
        rmse[k++] = errors[1].rmse;
    }
    std::printf("[ measured ] low sun sharpness: auto rmse e15 / e90 = %.5f / %.5f = %.2f\n", rmse[1], rmse[0],
                rmse[1] / rmse[0]);
    EXPECT_LE(rmse[1], 1.5 * rmse[0]);
}

// 5. Sun-direction edge cases through the GPU path, on a 30 %-open random mask 1.2 m up.
FloatImage mask_map(const vk::Context& ctx, double elevation, double azimuth, GroundRect rect) {
    static const scene::Scene mask = scene::random_mask_plate(1.2f, 0.6f, 0.3f, 0.01f, 11);
    test::GroundRequest q;
    q.elevation = elevation;
    q.azimuth = azimuth;
    q.rect = rect;
    q.width = q.height = 64;
    return test::render_ground(ctx, mask, q);
}

double max_abs_diff(const FloatImage& a, const FloatImage& b) {
    double m = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        m = std::max(m, std::abs(double(a.values[i]) - b.values[i]));
    return m;
}

TEST_F(GpuTest, AzimuthWrapsAroundWholeTurns) {
    // Sun 50 degrees up in the north: receivers below the mask's middle, h / tan e south.
    const double off = 1.2 / std::tan(50 * M_PI / 180);
    const GroundRect rect{-0.15, off - 0.15, 0.15, off + 0.15};
    const FloatImage a0 = mask_map(*ctx, 50, 0, rect);
    const FloatImage a360 = mask_map(*ctx, 50, 360, rect);
    const FloatImage a720 = mask_map(*ctx, 50, -720, rect);
    std::printf("[ measured ] azimuth wrap: max |V(360) - V(0)| %.3g, max |V(-720) - V(0)| %.3g\n",
                max_abs_diff(a360, a0), max_abs_diff(a720, a0));
    EXPECT_LE(max_abs_diff(a360, a0), 1e-5);
    EXPECT_LE(max_abs_diff(a720, a0), 1e-5);
}

TEST_F(GpuTest, ZenithAgreesWithNearZenith) {
    const GroundRect rect{-0.15, -0.15, 0.15, 0.15};
    const FloatImage zenith = mask_map(*ctx, 90, 180, rect);
    const FloatImage near = mask_map(*ctx, 89.999, 180, rect);
    const test::MapErrors e = test::compare_maps(near.values, zenith.values);
    // 0.001 degrees moves the pattern by 1.2 m * 1.7e-5 = 0.02 mm, a 200th of a pixel.
    std::printf("[ measured ] zenith: e 89.999 vs 90: rmse %.3g, max %.3g\n", e.rmse, e.max_abs);
    EXPECT_LE(e.rmse, 2e-3);
    EXPECT_LE(e.max_abs, 2e-2);
}

TEST_F(GpuTest, GrazingSunGivesAFiniteMapInZeroOne) {
    // At 0.5 degrees the mask's shadow lies 137 m south of it; look there, with a 30 cm
    // crop (the sun map is capped at 4096 texels).
    const double off = 1.2 / std::tan(0.5 * M_PI / 180);
    const GroundRect rect{-0.15, off - 0.15, 0.15, off + 0.15};
    const FloatImage v = mask_map(*ctx, 0.5, 0, rect);
    float lo = 1, hi = 0;
    size_t bad = 0;
    double mean = 0;
    for (float x : v.values) {
        if (!std::isfinite(x) || x < 0 || x > 1) ++bad;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        mean += x / double(v.values.size());
    }
    EXPECT_EQ(bad, 0u);
    // Seen from 137 m at 0.5 degrees the 1.2 m plate is a sliver 0.08 mrad tall across a
    // 9.3 mrad sun, so V ~ 0.99; the reference says how much.
    test::GroundRequest q;
    q.elevation = 0.5;
    q.azimuth = 0;
    q.rect = rect;
    q.width = q.height = 64;
    const test::ReferenceMap ref =
        reference_for(scene::random_mask_plate(1.2f, 0.6f, 0.3f, 0.01f, 11), q, "grazing e0.5", 144);
    std::printf("[ measured ] grazing sun e 0.5: V in [%.4f, %.4f], %zu values non-finite or outside [0, 1]; "
                "mean V %.4f, reference %.4f\n",
                lo, hi, bad, mean, ref.mean);
    // The true kernel would be ~1650 texels at the asked density; the coarsened map keeps it
    // within the tables (see VeryWideKernelsCoarsenTheMapInsteadOfTruncating).
    EXPECT_NEAR(mean, ref.mean, 0.005);
}

// The SAT's span tables and the blocker search stop at SunKernelPass::kMaxRadius = 127
// texels (a 255^2 box must fit 32 bits), but fit_light_space does not coarsen the map to
// keep kernels within it: a fine ground texel under a lowish sun gives radii above 127,
// and the kernel is silently truncated. Here: a 5 mm hole 2 m up, sun at 20 degrees, a
// 3 cm crop in the middle of its 5 cm x 16 cm spot at 0.3 mm a pixel (kernel ~170 texels).
TEST_F(GpuTest, VeryWideKernelsCoarsenTheMapInsteadOfTruncating) {
    const sun::SunFrame frame = sun::make_sun_frame(20, 180);
    const sun::SpotPrediction spot = sun::predict_spot(frame, {0, 2.0, 0});
    const scene::Scene plate = scene::pinhole_plate(2.0f, 1.0f, {scene::HoleShape::Circle, 0.005f, 0, 0});
    test::GroundRequest q;
    q.elevation = 20;
    q.azimuth = 180;
    q.rect = square(spot.centre, 0.015);
    q.width = q.height = 96;
    DappledFrame f;
    const FloatImage v = test::render_ground(*ctx, plate, q, &f);
    const test::ReferenceMap ref = reference_for(plate, q, "truncated kernel");
    double mean = 0;
    for (float x : v.values)
        mean += x / double(v.values.size());
    const double ratio = mean / ref.mean;
    std::printf("[ measured ] kernel radius %.0f texels (table limit %d): mean V %.5f, reference %.5f, ratio %.3f\n",
                f.ls.max_kernel_radius_texels, SunKernelPass::kMaxRadius, mean, ref.mean, ratio);
    // Needs ~296 texels at the asked density: fit_light_space coarsens the texel instead.
    EXPECT_TRUE(f.ls.kernel_capped);
    EXPECT_LE(f.ls.max_kernel_radius_texels, double(SunKernelPass::kMaxRadius));
    EXPECT_NEAR(ratio, 1.0, 0.05);
}
