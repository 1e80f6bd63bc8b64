// The layered method: exact limits, energy, the pinhole ellipse, K = 1 equal to the
// single-layer sat, and two plates 3 m apart with offset holes, where one layer at the
// mean depth cannot see light that passes both holes at an angle and K >= 2 slabs can;
// the joint combine (exact product where one slab is partial, the joint integral where
// two are, its error against the grid size) and auto's choice of slabs.

#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/reference/reference.hpp"
#include "method_checks.hpp"
#include "plan/choose_method.hpp"
#include "plan/slabs.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

test::MethodParams slabs(int k) {
    test::MethodParams p;
    p.layers = k;
    return p;
}

} // namespace

TEST_F(GpuTest, LayeredOpenSkyIsExactlyOneAndOpaqueIsZero) {
    const scene::Scene open = scene::box({40, 3, 40}, {0.5, 0.5, 0.5});
    scene::Scene plates = scene::box({0, 2, 0}, {3, 0.02, 3});
    plates.append(scene::box({0, 5, 0}, {3, 0.02, 3})); // two opaque slabs
    test::GroundRequest q;
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 64;
    q.method = KernelMethod::Layered;
    for (int k : {1, 4}) {
        for (double e : {90.0, 35.0}) {
            q.elevation = e;
            for (float x : test::render_method(*ctx, open, q, slabs(k)).values)
                ASSERT_EQ(x, 1.0f) << "open sky, " << k << " slabs, elevation " << e;
        }
        q.elevation = 90;
        for (float x : test::render_method(*ctx, plates, q, slabs(k)).values)
            ASSERT_EQ(x, 0.0f) << k << " slabs";
    }
}

TEST_F(GpuTest, LayeredConservesEnergy) {
    for (int k : {1, 3}) {
        const double ratio = test::energy_ratio(*ctx, KernelMethod::Layered, slabs(k));
        std::printf("[ measured ] layered %d slabs: energy / open area %.5f\n", k, ratio);
        EXPECT_NEAR(ratio, 1.0, 1e-3) << k << " slabs";
    }
}

TEST_F(GpuTest, LayeredPinholeSpotIsThePredictedEllipse) {
    for (const auto& [e, a] : {std::pair{90.0, 180.0}, std::pair{45.0, 120.0}}) {
        const test::SpotCheck c = test::measure_pinhole_spot(*ctx, e, a, KernelMethod::Layered, slabs(3));
        std::printf("[ measured ] layered spot e %.0f: semi-axes %.2f x %.2f mm (predicted %.2f x %.2f), energy %.4f\n",
                    e, 1e3 * c.semi_across, 1e3 * c.semi_along, 1e3 * c.predicted.semi_across,
                    1e3 * c.predicted.semi_along, c.energy_ratio);
        EXPECT_NEAR(c.centroid.x, c.predicted.centre.x, c.texel) << "e " << e;
        EXPECT_NEAR(c.centroid.y, c.predicted.centre.z, c.texel) << "e " << e;
        EXPECT_NEAR(c.semi_across, c.predicted.semi_across, c.texel) << "e " << e;
        EXPECT_NEAR(c.semi_along, c.predicted.semi_along, c.texel) << "e " << e;
        EXPECT_NEAR(c.axis_correlation, 0.0, 0.05) << "e " << e;
        EXPECT_NEAR(c.energy_ratio, 1.0, 0.01) << "e " << e;
    }
}

TEST_F(GpuTest, LayeredWithOneSlabIsTheSingleLayerSat) {
    const scene::Scene mask = scene::random_mask_plate(3.0f, 1.5f, 0.3f, 0.01f, 7);
    test::GroundRequest q;
    q.elevation = 40;
    q.azimuth = 150;
    const sun::SpotPrediction below = sun::predict_spot(sun::make_sun_frame(q.elevation, q.azimuth), {0, 3, 0});
    q.rect = {below.centre.x - 0.2, below.centre.z - 0.2, below.centre.x + 0.2, below.centre.z + 0.2};
    q.width = q.height = 96;
    q.method = KernelMethod::Sat;
    const FloatImage sat = test::render_ground(*ctx, mask, q);
    q.method = KernelMethod::Layered;
    const FloatImage layered = test::render_method(*ctx, mask, q, slabs(1));
    const test::Difference d = test::difference(layered.values, sat.values);
    std::printf("[ measured ] layered K = 1 vs sat: max |difference| %.3g\n", d.max_abs);
    EXPECT_EQ(d.max_abs, 0.0) << "one slab is the sun map: the same passes on the same data";
}

namespace {

/// RMSE against the reference of sat (one layer) and of layered with 2 and 4 slabs.
struct LayerErrors {
    double sat = 0, k2 = 0, k4 = 0, noise = 0;
};

LayerErrors errors_against_reference(const vk::Context& ctx, const scene::Scene& scene, test::GroundRequest q,
                                     const char* label) {
    const sun::Shape shape = sun::Shape::disk();
    const sun::SunFrame frame = sun::make_sun_frame(q.elevation, q.azimuth);
    reference::Options options;
    options.samples = 64;
    auto trace = [&](uint64_t seed) {
        options.seed = seed;
        return reference::ground_visibility(scene, shape, frame, q.rect.x0, q.rect.z0, q.rect.x1, q.rect.z1,
                                            int(q.width), int(q.height), options);
    };
    const std::vector<float> truth = trace(1);
    double mean = 0;
    for (float v : truth)
        mean += v;
    mean /= double(truth.size());
    EXPECT_GT(mean, 0.002) << label << ": some light must reach the receivers";

    LayerErrors e;
    e.noise = test::difference(trace(2), truth).rmse / std::sqrt(2.0); // one 64-sample map's own noise
    q.method = KernelMethod::Sat;
    const FloatImage sat = test::render_ground(ctx, scene, q);
    e.sat = test::difference(sat.values, truth).rmse;
    q.method = KernelMethod::Layered;
    EXPECT_EQ(test::difference(test::render_method(ctx, scene, q, slabs(1)).values, sat.values).max_abs, 0.0)
        << label << ": K = 1 is the single-layer sat";
    e.k2 = test::difference(test::render_method(ctx, scene, q, slabs(2)).values, truth).rmse;
    e.k4 = test::difference(test::render_method(ctx, scene, q, slabs(4)).values, truth).rmse;
    std::printf("[ measured ] %s: rmse vs reference (64 samples, own noise %.4f, mean V %.4f): sat %.4f, "
                "layered K=2 %.4f, K=4 %.4f\n",
                label, e.noise, mean, e.sat, e.k2, e.k4);
    return e;
}

} // namespace

TEST_F(GpuTest, LayeredBeatsOneLayerOnStackedPlates) {
    // Two plates 3 m apart (3 m and 6 m up), 3 cm square holes: the upper hole sits on the
    // lower one's ray toward the sun, moved sideways by `offset`. At 3 cm no ray along L
    // passes both, but rays up to alpha off it do (3 m tan(alpha) = 1.4 cm): one layer sees
    // no light; layered sees it, and its joint integral where both plates are partial
    // matches the reference within the reference's own noise (the product of slabs alone
    // let through too much: it ignores that the two holes pass different parts of the sun).
    for (double e : {90.0, 60.0})
        for (double offset : {0.03, 0.015}) {
            const sun::SunFrame frame = sun::make_sun_frame(e, 180);
            const glm::dvec3 up = frame.L * (3.0 / frame.L.y); // hole 1 to the upper plate along L
            const scene::Scene plates =
                scene::stacked_plates(3.0f, 6.0f, {scene::HoleShape::Square, 0.03f, 0.0f, 0.0f},
                                      {scene::HoleShape::Square, 0.03f, float(up.x + offset), float(up.z)}, 3.0f);
            test::GroundRequest q;
            q.elevation = e;
            q.azimuth = 180;
            const glm::dvec3 c = sun::predict_spot(frame, {0.0, 3.0, 0.0}).centre;
            q.rect = {c.x - 0.06, c.z - 0.06, c.x + 0.08, c.z + 0.06};
            q.width = 84;
            q.height = 72;
            char label[64];
            std::snprintf(label, sizeof label, "stacked plates e %.0f offset %.1f cm", e, 100 * offset);
            const LayerErrors err = errors_against_reference(*ctx, plates, q, label);
            // Measured: sat 0.019-0.028, layered 0.006-0.010 (reference noise 0.006-0.010).
            EXPECT_LT(err.k2, 0.6 * err.sat) << label;
            EXPECT_LT(err.k4, 0.6 * err.sat) << label;
            EXPECT_LT(err.k4, 1.5 * err.noise + 0.002) << label;
        }
}

TEST_F(GpuTest, LayeredBeatsOneLayerOnTwoRandomCanopies) {
    // Two independent 50 %-open masks of 1 cm cells at 3 m and 6 m: the case the product of
    // slab visibilities assumes (independent transmittances).
    scene::Scene canopy = scene::random_mask_plate(3.0f, 1.5f, 0.5f, 0.01f, 7);
    canopy.append(scene::random_mask_plate(6.0f, 2.5f, 0.5f, 0.01f, 11));
    for (double e : {90.0, 60.0}) {
        test::GroundRequest q;
        q.elevation = e;
        q.azimuth = 180;
        const glm::dvec3 c = sun::predict_spot(sun::make_sun_frame(e, 180), {0.0, 3.0, 0.0}).centre;
        q.rect = {c.x - 0.1, c.z - 0.1, c.x + 0.1, c.z + 0.1};
        q.width = q.height = 80;
        char label[64];
        std::snprintf(label, sizeof label, "two random canopies e %.0f", e);
        const LayerErrors err = errors_against_reference(*ctx, canopy, q, label);
        EXPECT_LT(err.k2, 0.9 * err.sat) << label;
        EXPECT_LT(err.k4, 0.9 * err.sat) << label;
    }
}

// The joint combine: V = int S(d) prod_k T_k(x + t_k d) dd / int S where two or more slabs
// are partial over a receiver's kernel, prod V_k elsewhere.

TEST(LayeredJoint, GridSizeFollowsTheErrorBudget) {
    JointOptions o;
    o.error_budget = 0.004; // (0.5 / 0.004)^(2/3) = 25
    EXPECT_EQ(joint_samples_per_axis(o), 25);
    o.error_budget = 0.01; // 13.6
    EXPECT_EQ(joint_samples_per_axis(o), 14);
    o.error_budget = 0.5;
    EXPECT_EQ(joint_samples_per_axis(o), 4);
    o.error_budget = 1e-6;
    EXPECT_EQ(joint_samples_per_axis(o), 32);
    o.samples_per_axis = 9;
    EXPECT_EQ(joint_samples_per_axis(o), 9);
    o.samples_per_axis = 1;
    EXPECT_THROW(joint_samples_per_axis(o), InputError);
    o.samples_per_axis = 0;
    o.error_budget = 0.0;
    EXPECT_THROW(joint_samples_per_axis(o), InputError);
}

TEST(LayeredJoint, AutoWantsLayersWhereKernelsDifferByATexel) {
    LightSpace ls;
    ls.L = {0.0, std::sin(30 * M_PI / 180), -std::cos(30 * M_PI / 180)};
    ls.texel = 0.004;
    scene::Bounds plate, plates;
    plate.extend({-1, 2.0f, -1});
    plate.extend({1, 2.01f, 1}); // 1 cm thick: 0.02 / 0.5 * 4.65e-3 / 0.004 = 0.02 texels
    plates.extend({-1, 1.5f, -1});
    plates.extend({1, 4.5f, 1}); // 3 m: 7 texels
    std::string why;
    EXPECT_FALSE(casters_need_layers(plate, ls, 0.2666, &why)) << why;
    EXPECT_TRUE(casters_need_layers(plates, ls, 0.2666, &why)) << why;
    EXPECT_NE(why.find("7.0 texels"), std::string::npos) << why;
}

namespace {

/// Two 30 %-open random masks, 3 m and 6 m up, side by side so that their shadows never
/// meet: no receiver has two partial slabs.
scene::Scene masks_side_by_side() {
    scene::Scene s = scene::random_mask_plate(3.0f, 0.1f, 0.3f, 0.005f, 3);
    scene::Scene upper = scene::random_mask_plate(6.0f, 0.1f, 0.3f, 0.005f, 4);
    for (scene::Mesh& m : upper.meshes)
        for (glm::vec3& p : m.positions)
            p.x += 0.35f;
    s.append(upper);
    return s;
}

/// The stacked plates of accuracy_test.cpp: holes of 2.5 cm and 6 cm (/ sin e), 1.5 m and
/// 4.5 m up, the upper one 1 cm off the lower one's ray; a crop on the lower hole's light.
scene::Scene offset_holes(const sun::SunFrame& f, test::GroundRequest& q) {
    const double sin_e = f.L.y;
    const glm::dvec2 toward(f.L.x / sin_e, f.L.z / sin_e);
    const glm::dvec2 upper = 3.0 * toward + 0.01 * glm::dvec2(f.R.x, f.R.z);
    const glm::dvec2 c = -1.5 * toward;
    const double reach = 1.3 * (0.0125 / sin_e + 0.007 / (sin_e * sin_e)) + 0.01;
    q.rect = {c.x - reach, c.y - reach, c.x + reach, c.y + reach};
    return scene::stacked_plates(1.5f, 4.5f, {scene::HoleShape::Circle, float(0.025 / sin_e), 0, 0},
                                 {scene::HoleShape::Circle, float(0.06 / sin_e), float(upper.x), float(upper.y)},
                                 float(glm::length(upper) + 1.0));
}

test::MethodParams joint(bool on, int samples_per_axis = 0) {
    test::MethodParams p;
    p.joint.enabled = on;
    p.joint.samples_per_axis = samples_per_axis;
    return p;
}

} // namespace

TEST_F(GpuTest, LayeredJointIsTheProductWhereAtMostOneSlabIsPartial) {
    const scene::Scene masks = masks_side_by_side();
    for (const auto& [e, a] : {std::pair{90.0, 180.0}, std::pair{75.0, 160.0}}) {
        const sun::SunFrame f = sun::make_sun_frame(e, a);
        const glm::dvec3 lo = sun::predict_spot(f, {0, 3, 0}).centre, hi = sun::predict_spot(f, {0.35, 6, 0}).centre;
        test::GroundRequest q;
        q.elevation = e;
        q.azimuth = a;
        q.rect = {std::min(lo.x, hi.x) - 0.13, std::min(lo.z, hi.z) - 0.13, std::max(lo.x, hi.x) + 0.13,
                  std::max(lo.z, hi.z) + 0.13};
        q.width = uint32_t(std::lround(q.rect.width() / 0.005));
        q.height = uint32_t(std::lround(q.rect.depth() / 0.005));
        q.method = KernelMethod::Layered;
        DappledFrame frame;
        const FloatImage with = test::render_method(*ctx, masks, q, joint(true), &frame);
        const FloatImage without = test::render_method(*ctx, masks, q, joint(false));
        const test::Difference d = test::difference(with.values, without.values);
        double mean = 0;
        for (float v : with.values)
            mean += v / double(with.values.size());
        std::printf(
            "[ measured ] masks side by side e %.0f: joint vs product max |difference| %.3g, mean V %.3f (%s)\n", e,
            d.max_abs, mean, frame.method_reason.c_str());
        EXPECT_NE(frame.method_reason.find("joint"), std::string::npos);
        EXPECT_GT(mean, 0.2) << "the receivers must see both masks' light";
        EXPECT_LT(mean, 0.9);
        EXPECT_EQ(d.max_abs, 0.0) << "one partial slab: the joint pass keeps prod V_k bit for bit";
    }
}

TEST_F(GpuTest, LayeredJointIntegralFollowsOffsetHoles) {
    // Where both plates are partial the product darkens (it treats the holes' light as
    // independent); the joint integral follows the overlap of the two holes as it shifts
    // with the direction. Reference: Embree, 256 directions per pixel.
    for (const auto& [e, a] : {std::pair{62.0, 120.0}, std::pair{35.0, 300.0}}) {
        const sun::SunFrame f = sun::make_sun_frame(e, a);
        test::GroundRequest q;
        q.elevation = e;
        q.azimuth = a;
        q.width = q.height = 64;
        q.method = KernelMethod::Layered;
        const scene::Scene plates = offset_holes(f, q);
        reference::Options options;
        options.samples = 256;
        const std::vector<float> truth = reference::ground_visibility(plates, sun::Shape::disk(), f, q.rect.x0,
                                                                      q.rect.z0, q.rect.x1, q.rect.z1, 64, 64, options);
        const test::Difference j = test::difference(test::render_method(*ctx, plates, q, joint(true)).values, truth);
        const test::Difference p = test::difference(test::render_method(*ctx, plates, q, joint(false)).values, truth);
        std::printf("[ measured ] offset holes e %.0f: joint rmse %.4f bias %+.5f, product rmse %.4f bias %+.5f\n", e,
                    j.rmse, j.bias, p.rmse, p.bias);
        // auto runs this, and says why.
        q.method = KernelMethod::Auto;
        DappledFrame frame;
        const FloatImage by_auto = test::render_ground(*ctx, plates, q, &frame);
        EXPECT_EQ(frame.method, KernelMethod::Layered) << frame.method_reason;
        EXPECT_NE(frame.method_reason.find("casters at depths whose kernels differ by"), std::string::npos)
            << frame.method_reason;
        EXPECT_NE(frame.method_reason.find("joint integral"), std::string::npos) << frame.method_reason;
        EXPECT_LT(test::difference(by_auto.values, truth).rmse, 0.5 * p.rmse);
        EXPECT_LT(j.rmse, 0.5 * p.rmse);
        EXPECT_LT(std::abs(j.bias), 0.003);
        EXPECT_LT(p.bias, -0.005);
    }
}

TEST_F(GpuTest, LayeredJointErrorFallsWithTheGrid) {
    // Against a 64 x 64 grid, receivers whose value the grid changes (those with two
    // partial slabs) err about as the error model says, 0.5 n^-1.5 on an edge, or less.
    const sun::SunFrame f = sun::make_sun_frame(50, 220);
    test::GroundRequest q;
    q.elevation = 50;
    q.azimuth = 220;
    q.width = q.height = 64;
    q.method = KernelMethod::Layered;
    const scene::Scene plates = offset_holes(f, q);
    const FloatImage fine = test::render_method(*ctx, plates, q, joint(true, 64));
    double last = 1.0;
    for (int n : {6, 12, 24}) {
        const FloatImage v = test::render_method(*ctx, plates, q, joint(true, n));
        double sum = 0;
        int changed = 0;
        for (size_t i = 0; i < v.values.size(); ++i) {
            const double d = double(v.values[i]) - fine.values[i];
            if (d == 0.0) continue;
            sum += d * d;
            ++changed;
        }
        const double rms = changed ? std::sqrt(sum / changed) : 0.0, model = 0.5 * std::pow(n, -1.5);
        std::printf("[ measured ] joint grid %d x %d: rms %.4f over %d receivers with 2+ partial slabs (model %.4f)\n",
                    n, n, rms, changed, model);
        EXPECT_GT(changed, 100) << "the crop must hold receivers with two partial slabs";
        EXPECT_LE(rms, model) << n;
        EXPECT_LT(rms, last) << n;
        last = rms;
    }
}

// Cost, run by hand without validation (the timings would measure the layer):
//   KOMOREBI_VALIDATION=off build/bin/komorebi_physics_tests --gtest_also_run_disabled_tests
//     --gtest_filter='*LayeredJointCost*'
// Wall clock per frame, submit to fence (lavapipe's timestamps miss some compute
// dispatches): the small tree's whole shadow at sun maps of 1024^2 and 2048^2, sat, the
// product of 4 slabs and the joint combine: a 2-frame run less a 1-frame run of one
// renderer whose pipelines and tables are built.
TEST_F(GpuTest, DISABLED_LayeredJointCost) {
    scene::TreeParams p;
    p.height = 4.5f;
    p.crown_base = 1.8f;
    p.crown_radius = 1.2f;
    p.leaves = 2500;
    p.leaf_min = 0.04f;
    p.leaf_max = 0.07f;
    const scene::Scene tree = scene::procedural_tree(p, 5);
    struct Variant {
        const char* name;
        KernelMethod method;
        JointOptions joint;
    };
    JointOptions off, coarse;
    off.enabled = false;
    coarse.samples_per_axis = 16;
    const Variant variants[] = {{"sat", KernelMethod::Sat, {}},
                                {"layered K=4, product", KernelMethod::Layered, off},
                                {"layered K=4, joint 16x16", KernelMethod::Layered, coarse},
                                {"layered K=4, joint (default budget)", KernelMethod::Layered, {}}};
    for (double e : {58.0, 27.0})
        for (uint32_t size : {1024u, 2048u}) {
            const sun::SunFrame f = sun::make_sun_frame(e, 137);
            const glm::dvec3 c = sun::predict_spot(f, {0, 3.15, 0}).centre;
            const double reach = 1.3 + 3.15 / std::tan(e * M_PI / 180) * 0.5;
            HeadlessRenderer renderer(*ctx, tree, sun::Shape::disk(), glm::dvec3(0.0));
            double sat_ms = 0;
            for (const Variant& v : variants) {
                HeadlessRequest r;
                r.settings.sun_elevation_deg = e;
                r.settings.sun_azimuth_deg = 137;
                r.settings.method = v.method;
                r.settings.joint = v.joint;
                r.settings.receivers = {c.x - reach, c.z - reach, c.x + reach, c.z + reach};
                r.settings.sun_map_size = size;
                r.ground_width = r.ground_height = 64;
                renderer.run(r); // builds pipelines and tables
                auto timed = [&](uint32_t frames) {
                    r.frames = frames;
                    const auto t0 = std::chrono::steady_clock::now();
                    renderer.run(r);
                    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                };
                const double one = timed(1), ms = timed(2) - one;
                if (v.method == KernelMethod::Sat) sat_ms = ms;
                std::printf("[ measured ] cost e %.0f, %u^2 sun map: %-36s %8.1f ms a frame (%.2f x sat)\n", e, size,
                            v.name, ms, ms / sat_ms);
                EXPECT_LT(ms, 12.0 * sat_ms) << v.name;
            }
        }
}
