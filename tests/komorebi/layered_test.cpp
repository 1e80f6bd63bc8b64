// The layered method: exact limits, energy, the pinhole ellipse, K = 1 equal to the
// single-layer sat, and two plates 3 m apart with offset holes, where one layer at the
// mean depth cannot see light that passes both holes at an angle and K >= 2 slabs can.

#include <cstdio>

#include <gtest/gtest.h>

#include "gpu_test.hpp"
#include "komorebi/reference/reference.hpp"
#include "method_checks.hpp"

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
        for (float x : test::render_method(*ctx, plates, q, slabs(k)).values) ASSERT_EQ(x, 0.0f) << k << " slabs";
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
        std::printf("[ measured ] layered spot e %.0f: semi-axes %.2f x %.2f mm (predicted %.2f x %.2f), energy %.4f\n", e,
                    1e3 * c.semi_across, 1e3 * c.semi_along, 1e3 * c.predicted.semi_across, 1e3 * c.predicted.semi_along,
                    c.energy_ratio);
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
    for (float v : truth) mean += v;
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
    // no light, layered sees it (too much: the product ignores that the two holes pass
    // different parts of the sun). At 1.5 cm both see part of it and tie within the noise.
    for (double e : {90.0, 60.0})
        for (double offset : {0.03, 0.015}) {
            const sun::SunFrame frame = sun::make_sun_frame(e, 180);
            const glm::dvec3 up = frame.L * (3.0 / frame.L.y); // hole 1 to the upper plate along L
            const scene::Scene plates = scene::stacked_plates(
                3.0f, 6.0f, {scene::HoleShape::Square, 0.03f, 0.0f, 0.0f},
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
            const double factor = offset > 0.02 ? 0.95 : 1.05;
            EXPECT_LT(err.k2, factor * err.sat) << label;
            EXPECT_LT(err.k4, factor * err.sat) << label;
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
