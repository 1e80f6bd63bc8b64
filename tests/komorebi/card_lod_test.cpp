// Thinned crowns of cards, judged by their outcome at the texel of a view's coarsest level:
// what thinning a clumped crown's cards (frame/card_lods.hpp, each level's growth calibrated
// to hide the sky full detail hides) does to the ground's transmittance over footprints of a
// few texels, and that the default draws every card.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"

#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

struct FootprintError {
    double bias = 0, rmse = 0, max = 0;
};

/// Thinned minus full over `k` x `k`-texel footprints, where the full crown shades them.
FootprintError footprint_error(const FloatImage& thinned, const FloatImage& full, uint32_t k) {
    FootprintError e;
    int n = 0;
    for (uint32_t j = 0; j + k <= full.height; j += k)
        for (uint32_t i = 0; i + k <= full.width; i += k) {
            double a = 0, b = 0;
            for (uint32_t y = j; y < j + k; ++y)
                for (uint32_t x = i; x < i + k; ++x)
                    a += thinned.at(x, y) / double(k * k), b += full.at(x, y) / double(k * k);
            if (b > 0.98) continue; // open ground beside the shade: both 1
            e.bias += a - b, e.rmse += (a - b) * (a - b), e.max = std::max(e.max, std::abs(a - b));
            ++n;
        }
    e.bias /= std::max(n, 1), e.rmse = std::sqrt(e.rmse / std::max(n, 1));
    return e;
}

} // namespace

TEST_F(GpuTest, ThinningAClumpedCrownKeepsItsMeanShadeNotItsGrain) {
    const scene::Scene maple = scene::procedural_tree(scene::tree_preset("maple"), 1u);
    test::GroundRequest q;
    q.elevation = 60;
    q.azimuth = 160;
    q.rect = {-8.0, -4.0, 8.0, 12.0};
    // 145 mm texels, a view's level 3: the maple's 7-10 cm leaves are drawn 1 in 16, 4 times as big.
    q.width = q.height = 110;
    q.method = KernelMethod::Sat;
    DappledFrame full_frame;
    const FloatImage full = test::render_ground(*ctx, maple, q, &full_frame); // the default
    HeadlessRenderer renderer(*ctx, maple, sun::Shape::create({}), glm::dvec3(0.0, 0.0, 4.0));
    HeadlessRequest r;
    r.settings.sun_elevation_deg = q.elevation;
    r.settings.sun_azimuth_deg = q.azimuth;
    r.settings.method = q.method;
    r.settings.receivers = q.rect;
    r.settings.ground_texel = q.rect.width() / q.width;
    r.settings.thin_card_crowns = true;
    r.ground_width = q.width, r.ground_height = q.height;
    const HeadlessResult thinned = renderer.run(r);
    // The leaves 7-10 cm, the texel 145 mm: one card in 4, twice as big.
    EXPECT_LT(4 * thinned.last_frame.triangles_drawn, full_frame.triangles_drawn + 4 * 2000u);
    const FootprintError e = footprint_error(thinned.ground, full, 4);
    std::printf("thinned - full over 4x4 texels: bias %+.4f, RMSE %.4f, max %.4f\n", e.bias, e.rmse, e.max);
    // Grown to keep the total card area, the kept cards spread out of the crown's clumps and
    // overlapped less: more shade (measured -0.017). Calibrated, the mean shade holds
    // (+0.0025), but the grain is coarser (RMS 0.069 over 4 x 4 texels: 16 times fewer, 4
    // times bigger leaves), beyond the 0.01 a level may change: so the sun maps draw every
    // card by default, and only the far field's mean (FarFieldPlan) takes the coarsest level.
    EXPECT_NEAR(e.bias, 0.0, 0.005);
    EXPECT_GT(e.rmse, 0.01) << "if thinning no longer coarsens the grain, turn thin_card_crowns on by default";
    EXPECT_LT(e.rmse, 0.09);
}
