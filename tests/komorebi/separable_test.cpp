// The separable method: exact limits (open sky, opaque plate), energy, the pinhole
// ellipse, and its error against brute falling with the rank on a random mask, with the
// ringing (V outside [0, 1]) measured rather than clamped.

#include "gpu_test.hpp"
#include "method_checks.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

test::MethodParams rank(int k) {
    test::MethodParams p;
    p.separable.rank = k;
    return p;
}

} // namespace

TEST_F(GpuTest, SeparableOpenSkyIsExactlyOneAndOpaqueIsZero) {
    const scene::Scene open = scene::box({40, 3, 40}, {0.5, 0.5, 0.5}); // a caster that shadows no receiver
    const scene::Scene plate = scene::box({0, 2, 0}, {3, 0.02, 3});
    test::GroundRequest q;
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 64;
    q.method = KernelMethod::Separable;
    for (int k : {1, 4, 0}) {
        for (double e : {90.0, 35.0}) {
            q.elevation = e;
            for (float x : test::render_method(*ctx, open, q, rank(k)).values)
                ASSERT_EQ(x, 1.0f) << "open sky, rank " << k << ", elevation " << e;
        }
        q.elevation = 90; // the plate's shadow covers the receivers
        for (float x : test::render_method(*ctx, plate, q, rank(k)).values)
            ASSERT_EQ(x, 0.0f) << "plate, rank " << k;
    }
}

TEST_F(GpuTest, SeparableConservesEnergy) {
    for (int k : {1, 2, 6}) {
        const double ratio = test::energy_ratio(*ctx, KernelMethod::Separable, rank(k));
        std::printf("[ measured ] separable rank %d: energy / open area %.5f\n", k, ratio);
        EXPECT_NEAR(ratio, 1.0, 1e-3) << "rank " << k;
    }
}

TEST_F(GpuTest, SeparablePinholeSpotIsThePredictedEllipse) {
    for (const auto& [e, a] : {std::pair{90.0, 180.0}, std::pair{45.0, 120.0}}) {
        const test::SpotCheck c = test::measure_pinhole_spot(*ctx, e, a, KernelMethod::Separable, rank(0));
        std::printf(
            "[ measured ] separable spot e %.0f: semi-axes %.2f x %.2f mm (predicted %.2f x %.2f), "
            "centroid off by %.2f mm, energy %.4f\n",
            e, 1e3 * c.semi_across, 1e3 * c.semi_along, 1e3 * c.predicted.semi_across, 1e3 * c.predicted.semi_along,
            1e3 * glm::length(c.centroid - glm::dvec2(c.predicted.centre.x, c.predicted.centre.z)), c.energy_ratio);
        EXPECT_NEAR(c.centroid.x, c.predicted.centre.x, c.texel) << "e " << e;
        EXPECT_NEAR(c.centroid.y, c.predicted.centre.z, c.texel) << "e " << e;
        EXPECT_NEAR(c.semi_across, c.predicted.semi_across, c.texel) << "e " << e;
        EXPECT_NEAR(c.semi_along, c.predicted.semi_along, c.texel) << "e " << e;
        EXPECT_NEAR(c.axis_correlation, 0.0, 0.05) << "e " << e;
        EXPECT_NEAR(c.energy_ratio, 1.0, 0.01) << "e " << e;
    }
}

TEST_F(GpuTest, SeparableErrorFallsWithRank) {
    // methods_test.cpp's random mask: 30 % open 1 cm cells at 3 m; kernels of ~9 texels.
    const scene::Scene plate = scene::random_mask_plate(3.0f, 1.5f, 0.3f, 0.01f, 7);
    sun::ShapeDesc crescent;
    crescent.kind = sun::ShapeKind::Eclipse;
    crescent.moon_dx_deg = 0.12;
    sun::ShapeDesc limb;
    limb.kind = sun::ShapeKind::LimbDarkened;
    limb.limb_u = 0.6;
    for (const auto& [name, shape] :
         {std::pair{"disk", sun::ShapeDesc{}}, std::pair{"limb", limb}, std::pair{"eclipse", crescent}}) {
        test::GroundRequest q;
        q.shape = shape;
        q.elevation = 90;
        q.rect = {-0.05, -0.05, 0.05, 0.05}; // 0.52 mm texels: kernel radius 27 texels
        q.width = q.height = 192;
        q.method = KernelMethod::Brute;
        const FloatImage brute = test::render_ground(*ctx, plate, q);
        q.method = KernelMethod::Separable;
        // Falls until brute's own tap sampling (trilinear over its mipmapped 256^2 shape,
        // against the exact box integrals here) dominates: ~1e-3 for the disk from rank 4.
        double previous = 1e9, first = 0;
        for (int k : {1, 2, 4, 8}) {
            DappledFrame frame;
            const FloatImage v = test::render_method(*ctx, plate, q, rank(k), &frame);
            const test::Difference d = test::difference(v.values, brute.values);
            size_t below = 0, above = 0;
            float lo = 1, hi = 0;
            for (float x : v.values) {
                below += x < 0.0f;
                above += x > 1.0f;
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
            std::printf("[ measured ] separable %s rank %d vs brute: rmse %.4f bias %.5f max %.3f; V in [%.4f, %.4f], "
                        "%zu texels < 0, %zu > 1 of %zu (%s)\n",
                        name, k, d.rmse, d.bias, d.max_abs, lo, hi, below, above, v.values.size(),
                        frame.method_reason.c_str());
            if (k == 1) first = d.rmse;
            if (k <= 4) {
                EXPECT_LT(d.rmse, previous) << name << " rank " << k << ": error must fall with the rank";
            } else {
                EXPECT_LT(d.rmse, previous * 1.15) << name << " rank " << k << ": at brute's floor";
            }
            if (k >= 4) {
                EXPECT_LT(std::abs(d.bias), 0.001) << name << " rank " << k;
                EXPECT_LT(d.rmse, 0.005) << name << " rank " << k;
            }
            previous = d.rmse;
        }
        EXPECT_LT(previous, 0.25 * first) << name << ": rank 8 against rank 1";
    }
}
