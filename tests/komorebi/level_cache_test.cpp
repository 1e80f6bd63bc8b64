// The level cache (CascadeOptions::level_cache) against fresh frames, walking through the
// 150 m forest at 1.4 m/s, 60 frames a second, looking ahead (every level in sight):
// - with the wind's time held (a paused game: the casters do not move), the module keeps its
//   levels and gives the view's V a fresh frame gives, bit for bit, while the camera walks;
// - with the wind blowing, a level kept while its leaves moved by up to cache_motion_texels
//   of its texels gives an error that grows with the threshold; the test prints it for
//   several (what the default, 0, is chosen from) and the default gives fresh frames;
// - judged against the truth at each frame's own wind time instead (the reference traced
//   through the casters posed at that time), levels that lag the wind by a frame or draw their
//   casters at rest add per distance band what the policies below print.

#include "casters/wind_pose.hpp"
#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"
#include "scene_setup.hpp"

#include <algorithm>
#include <array>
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
        r.cascades.wind_refresh = {1, 1, 1, 1}; // the motion bound alone decides (the policies below set their own)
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

namespace {

/// Distance bands from the eye (metres): roughly one cascade level each.
constexpr std::array<double, 5> kTruthBands = {2.0, 6.0, 15.0, 40.0, 100.0};
using BandErrors = std::array<double, kTruthBands.size() - 1>;

/// The truth at one frame's wind time at every 6th pixel of every 6th row on the ground:
/// the pixel, its band and the reference's V there.
struct TruthSample {
    size_t pixel, band;
    double v;
};
std::vector<TruthSample> truth_at(const scene::Scene& s, const HeadlessRequest& r, const HeadlessResult& frame) {
    const sun::SunFrame sun = sun::make_sun_frame(r.settings.sun_elevation_deg, r.settings.sun_azimuth_deg);
    const reference::ReferenceScene ref(posed_in_wind(s, r.settings.wind, glm::dvec3(0.0)));
    reference::Options options;
    options.samples = 256;
    std::vector<TruthSample> out;
    for (size_t i = 0; i < frame.view_visibility.values.size(); ++i) {
        if ((i % r.view_width) % 6 != 0 || (i / r.view_width) % 6 != 0) continue;
        const float* xyzw = &frame.view_positions[4 * i];
        const glm::dvec3 p(xyzw[0], xyzw[1], xyzw[2]);
        if (xyzw[3] < 0.5f || std::abs(p.y) > 2e-3) continue;
        const double d = glm::length(p - r.camera.position);
        const auto band = std::upper_bound(kTruthBands.begin(), kTruthBands.end(), d);
        if (band == kTruthBands.begin() || band == kTruthBands.end()) continue;
        out.push_back({i, size_t(band - kTruthBands.begin() - 1),
                       ref.visibility(p + 2e-3 * sun.L, sun::Shape::disk(), sun, options, i)});
    }
    return out;
}

/// RMSE per band of `frame` against `truth`.
BandErrors band_rmse(const HeadlessResult& frame, const std::vector<TruthSample>& truth) {
    BandErrors sum{}, n{};
    for (const TruthSample& t : truth) {
        const double e = frame.view_visibility.values[t.pixel] - t.v;
        sum[t.band] += e * e;
        n[t.band] += 1;
    }
    for (size_t b = 0; b < sum.size(); ++b)
        sum[b] = n[b] > 0 ? std::sqrt(sum[b] / n[b]) : 0.0;
    return sum;
}

} // namespace

TEST_F(GpuTest, LevelsThatLagTheWindStayNearTheTruthAtTheFramesOwnTime) {
    const scene::Scene s = scene::builtin_scene("forest");
    const Walk walk{samples::canopy_view(s, sun::make_sun_frame(60.0, 180.0))};
    struct Policy {
        const char* name;
        bool cache;
        std::array<uint32_t, kMaxLevels> refresh;
        int still_from;
    };
    const Policy policies[] = {
        {"fresh frames", false, {1, 1, 1, 1}, kMaxLevels},
        {"levels 2-3 every 2nd frame", true, {1, 1, 2, 2}, kMaxLevels},
        {"levels 1-3 every 2nd frame", true, {1, 2, 2, 2}, kMaxLevels},
        {"level 3 casters at rest", true, {1, 1, 1, 1}, 3},
        {"levels 2-3 casters at rest", true, {1, 1, 1, 1}, 2},
    };
    constexpr int kGraded[] = {kFrames - 2, kFrames - 1}; // one frame of each stagger
    std::vector<std::vector<HeadlessResult>> graded(std::size(policies));
    std::vector<uint32_t> reused(std::size(policies), 0);
    for (size_t p = 0; p < std::size(policies); ++p) {
        HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
        for (int f = 0; f < kFrames; ++f) {
            HeadlessRequest r = walk.frame(f, policies[p].cache, 0.0, false);
            r.cascades.wind_refresh = policies[p].refresh;
            r.cascades.still_casters_from = policies[p].still_from;
            HeadlessResult result = renderer.run(r);
            reused[p] += result.view.levels_reused;
            if (f >= kGraded[0]) graded[p].push_back(std::move(result));
        }
    }
    std::vector<BandErrors> errors(std::size(policies), BandErrors{});
    for (size_t g = 0; g < std::size(kGraded); ++g) {
        const HeadlessRequest r = walk.frame(kGraded[g], false, 0.0, false);
        const std::vector<TruthSample> truth = truth_at(s, r, graded[0][g]);
        std::array<size_t, kTruthBands.size() - 1> count{};
        for (const TruthSample& t : truth)
            ++count[t.band];
        std::printf("[ measured ] frame %d: truth at %zu / %zu / %zu / %zu ground points per band\n", kGraded[g],
                    count[0], count[1], count[2], count[3]);
        for (size_t p = 0; p < std::size(policies); ++p) {
            const BandErrors e = band_rmse(graded[p][g], truth);
            for (size_t b = 0; b < e.size(); ++b)
                errors[p][b] += e[b] * e[b] / double(std::size(kGraded));
        }
    }
    for (size_t p = 0; p < std::size(policies); ++p) {
        std::printf("[ measured ] %-27s %2u levels taken over %d frames; RMSE against the truth at the frame's time:",
                    policies[p].name, reused[p], kFrames);
        for (size_t b = 0; b < errors[p].size(); ++b)
            std::printf(" %.0f-%.0f m %.4f", kTruthBands[b], kTruthBands[b + 1], std::sqrt(errors[p][b]));
        std::printf("\n");
    }
    EXPECT_EQ(reused[0], 0u);
    for (size_t p = 1; p < std::size(policies); ++p)
        EXPECT_GT(reused[p], 0u) << policies[p].name << ": a policy that keeps nothing measures nothing";
    // The defaults: every band within 0.002 of fresh frames against the truth.
    const CascadeOptions defaults;
    for (size_t p = 1; p < std::size(policies); ++p) {
        if (policies[p].refresh != defaults.wind_refresh || policies[p].still_from != defaults.still_casters_from)
            continue;
        for (size_t b = 0; b < errors[p].size(); ++b)
            EXPECT_LE(std::sqrt(errors[p][b]), std::sqrt(errors[0][b]) + 0.002) << policies[p].name << ", band " << b;
    }
}
