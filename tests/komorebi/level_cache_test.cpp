// The level cache (CascadeOptions::level_cache) against fresh frames, walking through the
// 150 m forest at 1.4 m/s, 60 frames a second, looking ahead (every level in sight):
// - with the wind's time held (a paused game: the casters do not move), the module keeps its
//   levels and gives the view's V a fresh frame gives, bit for bit, while the camera walks;
// - with the wind blowing, a level kept while its leaves moved by up to cache_motion_texels
//   of its texels gives an error that grows with the threshold; the test prints it for
//   several (what the default, 0, is chosen from) and the default gives fresh frames.

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"
#include "scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <vector>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr int kFrames = 10;
constexpr double kStep = 1.0 / 60.0, kSpeed = 1.4; // seconds a frame, metres a second

struct Walk {
    samples::CanopyView view;
    /// Frame f's request: the camera walking toward the trunk looking ahead to the horizon
    /// (every level in sight), the wind at t = 20 s + f steps (20 s with `hold_wind`).
    HeadlessRequest frame(int f, bool cache, double threshold, bool hold_wind) const {
        HeadlessRequest r;
        r.view_width = 640;
        r.view_height = 360;
        r.view_visibility = true;
        r.view_picture = false;
        r.reuse_unchanged = cache;
        r.cascades.cache_motion_texels = threshold;
        r.settings.wind = make_wind_gpu(WindSettings{}, 20.0 + (hold_wind ? 0 : f) * kStep);
        const double distance = 7.0 - kSpeed * f * kStep;
        r.camera.position = view.focus + distance * view.away + glm::dvec3(0, 1.6, 0);
        r.camera.target = r.camera.position - 10.0 * view.away - glm::dvec3(0, 1.6, 0);
        r.camera.vertical_fov_deg = 60.0;
        return r;
    }
};

double rmse(const HeadlessResult& a, const HeadlessResult& b) {
    double sum = 0;
    for (size_t i = 0; i < a.view_visibility.values.size(); ++i) {
        const double d = a.view_visibility.values[i] - b.view_visibility.values[i];
        sum += d * d;
    }
    return std::sqrt(sum / double(a.view_visibility.values.size()));
}

/// The cached walk against `fresh` at `threshold`: RMSE over the frames, the worst frame's,
/// and the levels taken from the cache.
struct CacheRun {
    double rmse = 0, worst = 0;
    uint32_t reused = 0, levels = 0;
};
CacheRun cached_walk(const vk::Context& ctx, const scene::Scene& s, const Walk& walk, bool hold_wind, double threshold,
                     const std::vector<HeadlessResult>& fresh) {
    HeadlessRenderer renderer(ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    CacheRun run;
    for (int f = 0; f < kFrames; ++f) {
        const HeadlessResult cached = renderer.run(walk.frame(f, true, threshold, hold_wind));
        const double e = rmse(cached, fresh[size_t(f)]);
        run.worst = std::max(run.worst, e);
        run.rmse += e * e / kFrames;
        run.reused += cached.view.levels_reused;
        run.levels += uint32_t(cached.view.levels.size());
    }
    run.rmse = std::sqrt(run.rmse);
    return run;
}

std::vector<HeadlessResult> fresh_walk(const vk::Context& ctx, const scene::Scene& s, const Walk& walk,
                                       bool hold_wind) {
    HeadlessRenderer renderer(ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    std::vector<HeadlessResult> fresh;
    for (int f = 0; f < kFrames; ++f)
        fresh.push_back(renderer.run(walk.frame(f, false, 0.0, hold_wind)));
    return fresh;
}

} // namespace

TEST_F(GpuTest, LevelsKeptWhileTheWindHoldsGiveFreshFramesAsTheCameraWalks) {
    const scene::Scene s = scene::builtin_scene("forest");
    const Walk walk{samples::canopy_view(s, sun::make_sun_frame(60.0, 180.0))};
    const CacheRun run =
        cached_walk(*ctx, s, walk, true, CascadeOptions{}.cache_motion_texels, fresh_walk(*ctx, s, walk, true));
    std::printf("[ measured ] wind held: %u of %u levels taken from the cache over %d frames\n", run.reused, run.levels,
                kFrames);
    EXPECT_GT(run.reused, run.levels / 2) << "the coarse levels' windows hold over a 23 cm walk";
    EXPECT_EQ(run.worst, 0.0);
}

TEST_F(GpuTest, LevelsKeptWhileTheWindBlowsDifferFromFreshFramesByTheirLeavesMotion) {
    const scene::Scene s = scene::builtin_scene("forest");
    const Walk walk{samples::canopy_view(s, sun::make_sun_frame(60.0, 180.0))};
    const std::vector<HeadlessResult> fresh = fresh_walk(*ctx, s, walk, false);
    const CacheRun none = cached_walk(*ctx, s, walk, false, CascadeOptions{}.cache_motion_texels, fresh);
    EXPECT_EQ(none.reused, 0u);
    EXPECT_EQ(none.worst, 0.0) << "the default keeps nothing the wind moves";
    double previous = 0.0;
    for (double threshold : {0.25, 0.5, 1.0, 2.0}) {
        const CacheRun run = cached_walk(*ctx, s, walk, false, threshold, fresh);
        std::printf("[ measured ] cache_motion_texels %.2f: %u of %u levels taken from the cache over %d frames; V "
                    "against fresh frames: RMSE %.5f (worst frame %.5f)\n",
                    threshold, run.reused, run.levels, kFrames, run.rmse, run.worst);
        EXPECT_GT(run.reused, 0u) << threshold;
        EXPECT_GT(run.rmse, 0.0) << "a kept level's leaves stand still while the fresh frame's move";
        EXPECT_GE(run.rmse, previous) << "keeping levels longer cannot bring them nearer the fresh frames";
        previous = run.rmse;
    }
}
