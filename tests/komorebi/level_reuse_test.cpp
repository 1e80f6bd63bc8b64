// A still view's cascade levels are kept (LevelReuse): a frame whose levels' windows did
// not move runs view_visibility alone and gives the mask a fully computed frame gives; a
// camera walking a centimetre keeps its levels, one that walks 30 m recomputes them, and a
// new sun or a wind that moved on for seconds recomputes every level (level_cache_test: the
// coarse levels kept while the wind moves their leaves by less than half a texel).

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"
#include "maple_scene.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;
using kmr::test::maple_on_ground;

namespace {

HeadlessRequest eye_level_request() {
    HeadlessRequest r = kmr::test::eye_level_mask_request(160, 90);
    r.reuse_unchanged = true;
    return r;
}

/// Whether the frame's graph ran any pass of a level (a sun raster or a kernel): its lines
/// read "  [3] sun (graphics)".
bool ran_level_passes(const HeadlessResult& r) {
    return r.graph_text.find("] sun") != std::string::npos || r.graph_text.find("] kernel.") != std::string::npos;
}

/// Largest difference between two masks.
float largest_difference(const HeadlessResult& a, const HeadlessResult& b) {
    float worst = 0.0f;
    for (size_t i = 0; i < a.view_visibility.values.size(); ++i)
        worst = std::max(worst, std::abs(a.view_visibility.values[i] - b.view_visibility.values[i]));
    return worst;
}

} // namespace

TEST_F(GpuTest, StillFrameRunsOnlyThePerPixelPass) {
    const scene::Scene s = maple_on_ground();
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    HeadlessRequest r = eye_level_request();
    const HeadlessResult first = renderer.run(r);
    ASSERT_GE(first.view.levels.size(), 2u);
    EXPECT_EQ(first.view.levels_reused, 0u);
    EXPECT_TRUE(ran_level_passes(first));

    const HeadlessResult still = renderer.run(r);
    EXPECT_EQ(still.view.levels_reused, still.view.levels.size());
    EXPECT_FALSE(ran_level_passes(still)) << still.graph_text;
    EXPECT_NE(still.graph_text.find("view_visibility"), std::string::npos);
    EXPECT_EQ(largest_difference(first, still), 0.0f) << "the kept levels give the computed mask bit for bit";

    // A centimetre's walk keeps every window (they snap to 32 texels); the mask is the one
    // a fully computed frame at the new position gives.
    r.camera.position.x += 0.01;
    r.camera.target.x += 0.01;
    const HeadlessResult walked = renderer.run(r);
    EXPECT_EQ(walked.view.levels_reused, walked.view.levels.size());
    HeadlessRequest computed = r;
    computed.reuse_unchanged = false;
    EXPECT_LE(largest_difference(walked, renderer.run(computed)), 1.0f / 65535.0f);

    // Thirty metres: level 0 serves other ground now and is computed again.
    r.camera.position.x += 30.0;
    r.camera.target.x += 30.0;
    const HeadlessResult moved = renderer.run(r);
    EXPECT_LT(moved.view.levels_reused, moved.view.levels.size());
    EXPECT_TRUE(ran_level_passes(moved));
}

TEST_F(GpuTest, NewSunOrAnyWindRecomputesEveryLevel) {
    const scene::Scene s = maple_on_ground();
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    HeadlessRequest r = eye_level_request();
    renderer.run(r);
    r.settings.sun_elevation_deg = 55.0;
    const HeadlessResult new_sun = renderer.run(r);
    EXPECT_EQ(new_sun.view.levels_reused, 0u);

    // Wind that blew for 3 s since the still frame moved every leaf: nothing is reused, on that
    // frame or on the next (every level following the wind each frame, the first keeps none).
    r.cascades.wind_refresh = {1, 1, 1, 1};
    r.settings.wind = make_wind_gpu(WindSettings{}, 3.0);
    EXPECT_EQ(renderer.run(r).view.levels_reused, 0u);
    EXPECT_EQ(renderer.run(r).view.levels_reused, 0u);
    // Still again: the first still frame computes, the next reuses.
    r.settings.wind = {};
    EXPECT_EQ(renderer.run(r).view.levels_reused, 0u);
    EXPECT_GT(renderer.run(r).view.levels_reused, 0u);
}

TEST_F(GpuTest, TheFarFieldIsKeptWhileTheWindMovesTheLevels) {
    // 900 instanced card-built oaks over 300 m, looking level from eye height near the
    // centre: ground 100-150 m away lies past the last level, in the far field.
    const scene::Scene s = scene::builtin_scene("forest:900,300");
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    HeadlessRequest r = eye_level_request();
    r.camera = {{1.0, 1.6, 1.0}, {1.0, 1.2, -20.0}, 50.0};
    r.cascades.wind_refresh = {1, 1, 1, 1}; // every level follows the wind: the next frame computes them all
    r.settings.wind = make_wind_gpu(WindSettings{}, 0.0);
    const HeadlessResult first = renderer.run(r);
    ASSERT_TRUE(first.view.far.active);
    EXPECT_NE(first.graph_text.find("] far_field "), std::string::npos) << first.graph_text;
    EXPECT_GT(first.view.far.casters_drawn, 0u);

    // The wind moves on: every level is computed again, the far field is not (its texels
    // are metres; the wind moves leaves centimetres) and gives what a fresh one gives.
    r.settings.wind = make_wind_gpu(WindSettings{}, 0.5);
    const HeadlessResult next = renderer.run(r);
    ASSERT_TRUE(next.view.far.active);
    EXPECT_EQ(next.graph_text.find("] far_field "), std::string::npos) << next.graph_text;
    EXPECT_TRUE(ran_level_passes(next));
    HeadlessRequest fresh = r;
    fresh.reuse_unchanged = false;
    EXPECT_EQ(largest_difference(next, renderer.run(fresh)), 0.0f);
}
