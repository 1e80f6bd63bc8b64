// Thinned crowns of cards, judged by their outcome at the texel of a view's coarsest level:
// what thinning a clumped crown's cards (casters/card_lods.hpp, each level's growth calibrated
// to hide the sky full detail hides) does to the ground's transmittance over footprints of a
// few texels, and that the default draws every card.

#include "casters/card_lods.hpp"
#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <iterator>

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
    // 145 mm ground texels, a view's level 3; the sun map is forced to a level's light texel
    // (~126 mm), since a ground map's own texel would resolve the sun images. The leaves 7-10 cm:
    // one card in 4 is kept, twice as big. Each forced size puts the texel grid at another
    // phase against the leaves: a coarse hard shadow's mean moves by ~0.01 with it, so the
    // bias is averaged over six phases.
    q.width = q.height = 110;
    q.method = KernelMethod::Sat;
    HeadlessRenderer renderer(*ctx, maple, sun::Shape::create({}), glm::dvec3(0.0, 0.0, 4.0));
    double bias = 0.0;
    const uint32_t sizes[] = {158, 160, 162, 164, 166, 168};
    for (uint32_t size : sizes) {
        q.sun_map_size = size;
        DappledFrame full_frame;
        const FloatImage full = test::render_ground(*ctx, maple, q, &full_frame);
        HeadlessRequest r;
        r.settings.sun_elevation_deg = q.elevation;
        r.settings.sun_azimuth_deg = q.azimuth;
        r.settings.method = q.method;
        r.settings.receivers = q.rect;
        r.settings.ground_texel = q.rect.width() / q.width;
        r.settings.sun_map_size = q.sun_map_size;
        r.settings.thin_card_crowns = true;
        r.ground_width = q.width, r.ground_height = q.height;
        const HeadlessResult thinned = renderer.run(r);
        EXPECT_LT(4 * thinned.last_frame.triangles_drawn, full_frame.triangles_drawn + 4 * 2000u);
        const FootprintError e = footprint_error(thinned.ground, full, 4);
        std::printf("[ measured ] thinned - full at a %.1f mm sun texel, over 4x4 texels: bias %+.4f, RMSE %.4f, "
                    "max %.4f\n",
                    1e3 * full_frame.ls.texel, e.bias, e.rmse, e.max);
        EXPECT_NEAR(e.bias, 0.0, 0.03);
        EXPECT_GT(e.rmse, 0.01) << "if thinning no longer coarsens the grain, turn thin_card_crowns on by default";
        EXPECT_LT(e.rmse, 0.09);
        bias += e.bias / std::size(sizes);
    }
    std::printf("[ measured ] thinned - full, bias over the phases: %+.4f\n", bias);
    // Grown to keep the total card area, the kept cards spread out of the crown's clumps and
    // overlapped less: more shade (measured -0.017 at one phase). Calibrated, the mean shade
    // holds within +0.011 over the phases (-0.002 to +0.020 by phase), but the grain is
    // coarser (RMS 0.045-0.064 over 4 x 4 texels: 16 times fewer, 4 times bigger leaves),
    // beyond the 0.01 a level may change: so the sun maps draw every card by default, and only
    // the far field's mean (FarFieldPlan) takes the coarsest level.
    EXPECT_NEAR(bias, 0.0, 0.012);
}

namespace {

/// Mean and RMS of the difference between two pictures' luminance (8-bit sRGB codes / 255),
/// over the pixels where either differs from the sky-blue top-left pixel (the crown and the
/// ground under it), and how many those are.
struct PictureChange {
    double mean = 0, rms = 0;
    size_t pixels = 0;
};
PictureChange picture_change(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, uint32_t width,
                             uint32_t rows) {
    PictureChange c;
    const auto luma = [](const uint8_t* p) { return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0; };
    const double sky = luma(a.data());
    for (size_t i = 0; i < size_t(width) * rows; ++i) {
        const double la = luma(&a[4 * i]), lb = luma(&b[4 * i]);
        if (std::abs(la - sky) < 1e-3 && std::abs(lb - sky) < 1e-3) continue;
        c.mean += lb - la, c.rms += (lb - la) * (lb - la), ++c.pixels;
    }
    c.mean /= double(std::max<size_t>(c.pixels, 1)), c.rms = std::sqrt(c.rms / double(std::max<size_t>(c.pixels, 1)));
    return c;
}

} // namespace

TEST_F(GpuTest, AViewsCrownChangingLevelOfDetailChangesItAboutAsMuchAsTheWindDoes) {
    // A card-built oak seen from where its sprigs (cards of `side`) just reach the view's
    // threshold for one card in 4 (ViewDetail::kPixelsPerCard): stepping 2 % back thins it.
    // Stepping 2 % moves the foliage's pixels anyway; what the switch adds to that must stay
    // near what the wind's flicker changes between two frames 1/30 s apart, and the crown
    // must keep its brightness. Measured: the step 0.147 RMS, with the switch 0.163 (0.069
    // more, in quadrature), the wind 0.054, the mean +0.004. A dithered cross-fade would
    // hide the rest; the switch happens once, the flicker every frame.
    scene::Scene oak = scene::procedural_tree(scene::tree_preset("oak_cards"), 1u);
    oak.append(scene::ground_plane(40));
    const scene::Mesh& sprigs = oak.meshes[1];
    const float side = *card_side(sprigs, oak.materials[sprigs.material]);
    const scene::Bounds crown = sprigs.local_bounds();
    HeadlessRenderer renderer(*ctx, oak, sun::Shape::disk(), glm::dvec3(0.0));
    HeadlessRequest r;
    r.view_width = 640, r.view_height = 360;
    const double radians_per_pixel = 2.0 * std::tan(25.0 * M_PI / 180.0) / r.view_height;
    // Level 1 where the crown's nearest point lies side / (4 radians_per_pixel) away.
    const double threshold = side / (4.0 * radians_per_pixel);
    const glm::dvec3 centre = 0.5 * glm::dvec3(crown.min + crown.max);
    const auto camera_at = [&](double nearest) {
        double lo = 1.0, hi = 4.0 * nearest; // distance behind the crown's south face
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            const glm::dvec3 eye(centre.x, 1.6, crown.max.z + mid);
            const double d = glm::distance(eye, glm::clamp(eye, glm::dvec3(crown.min), glm::dvec3(crown.max)));
            (d < nearest ? lo : hi) = mid;
        }
        return Camera{{centre.x, 1.6, crown.max.z + lo}, centre, 50.0};
    };
    const auto frame = [&](double nearest, double seconds) {
        r.camera = camera_at(nearest);
        r.settings.wind = make_wind_gpu(WindSettings{}, seconds);
        return renderer.run(r);
    };
    const HeadlessResult full = frame(0.99 * threshold, 10.0);
    const HeadlessResult thinned = frame(1.01 * threshold, 10.0);
    const HeadlessResult windy = frame(0.99 * threshold, 10.0 + 1.0 / 30.0);
    const HeadlessResult nearer = frame(0.97 * threshold, 10.0); // the same 2 % step, no switch
    ASSERT_LT(thinned.view_triangles_drawn, full.view_triangles_drawn) << "the step back must thin the crown";
    const PictureChange pop = picture_change(full.rgba, thinned.rgba, r.view_width, r.view_height);
    const PictureChange flicker = picture_change(full.rgba, windy.rgba, r.view_width, r.view_height);
    const PictureChange step = picture_change(nearer.rgba, full.rgba, r.view_width, r.view_height);
    std::printf("crown %.0f m away (cards %.2f m): level switch mean %+.4f RMS %.4f over %zu pixels; the same step "
                "without one RMS %.4f; wind in 1/30 s mean %+.4f RMS %.4f\n",
                threshold, side, pop.mean, pop.rms, pop.pixels, step.rms, flicker.mean, flicker.rms);
    EXPECT_LT(std::abs(pop.mean), 0.01) << "the thinned crown keeps its brightness";
    const double added = std::sqrt(std::max(0.0, pop.rms * pop.rms - step.rms * step.rms));
    std::printf("the switch adds RMS %.4f, %.2f frames of wind flicker\n", added, added / flicker.rms);
    EXPECT_LT(added, 1.5 * flicker.rms) << "the switch shows well beyond the wind's flicker";
}
