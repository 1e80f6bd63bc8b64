// The fast methods agree with brute on random masks: a 30 %-open plate of 1 cm cells at
// 3 m, disk and crescent suns, low and high sun.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

struct Errors {
    double rmse = 0, bias = 0, max_abs = 0;
};

Errors compare(const FloatImage& a, const FloatImage& b) {
    Errors e;
    for (size_t i = 0; i < a.values.size(); ++i) {
        const double d = double(a.values[i]) - b.values[i];
        e.rmse += d * d;
        e.bias += d;
        e.max_abs = std::max(e.max_abs, std::abs(d));
    }
    const double n = double(a.values.size());
    e.rmse = std::sqrt(e.rmse / n);
    e.bias /= n;
    return e;
}

} // namespace

// Kernels of ~2 texels are barely resolved and the two methods rasterize their edges
// differently (area coverage by mips versus iso layers of it), so the tolerance is wider
// there; from ~9 texels on they agree to 1 %.
struct Tier {
    double half_size; // of the ground rectangle, metres
    uint32_t pixels;
    double max_rmse;
};

TEST_F(GpuTest, SatMatchesBruteOnRandomMasks) {
    for (const Tier tier : {Tier{0.3, 96, 0.03}, Tier{0.15, 192, 0.01}}) {
        const scene::Scene plate = scene::random_mask_plate(3.0f, 1.5f, 0.3f, 0.01f, 7);
        sun::ShapeDesc crescent;
        crescent.kind = sun::ShapeKind::Eclipse;
        crescent.moon_dx_deg = 0.12;
        for (const sun::ShapeDesc& shape : {sun::ShapeDesc{}, crescent})
            for (double e : {90.0, 40.0}) {
                test::GroundRequest q;
                q.shape = shape;
                q.elevation = e;
                q.azimuth = 150;
                // Receivers whose rays reach the plate's middle: h / tan e away from the sun.
                const sun::SpotPrediction below = sun::predict_spot(sun::make_sun_frame(e, q.azimuth), {0, 3, 0});
                const double h = tier.half_size;
                q.rect = {below.centre.x - h, below.centre.z - h, below.centre.x + h, below.centre.z + h};
                q.width = q.height = tier.pixels;
                q.method = KernelMethod::Brute;
                const FloatImage brute = test::render_ground(*ctx, plate, q);
                q.method = KernelMethod::Sat;
                const FloatImage sat = test::render_ground(*ctx, plate, q);
                const Errors err = compare(sat, brute);
                const std::string label = "e " + std::to_string(e) +
                                          (shape.kind == sun::ShapeKind::Eclipse ? " eclipse" : " disk") + ", " +
                                          std::to_string(tier.pixels) + " px";
                EXPECT_LT(err.rmse, tier.max_rmse) << label;
                std::printf("[ measured ] sat vs brute, %s: rmse %.4f bias %.5f max %.3f\n", label.c_str(), err.rmse,
                            err.bias, err.max_abs);
                EXPECT_LT(std::abs(err.bias), 0.002) << label;
                double mean = 0;
                for (float v : brute.values)
                    mean += v;
                mean /= double(brute.values.size());
                EXPECT_GT(mean, 0.1) << label << ": the mask must let light through";
                EXPECT_LT(mean, 0.6) << label << ": the mask must block light";
            }
    }
}
