// 10 000 frames in a row with every pass on (sun, SAT, kernel, ground map, lighting; skip
// rules off), wind blowing and the sun moving between four positions every 250 frames, so
// the graph's shape changes and its transients are rebuilt 40 times. Nothing may grow:
// the live device-memory allocations (kmr::vk::memory_allocation_counts) are the same at
// every checkpoint, and the resident set size stops growing after the first checkpoint.
// The module allocates no descriptor sets (push descriptors only), so there is no pool to
// exhaust. Tiny maps keep a frame cheap: this is about counts, not pixels.

#include "frame_driver.hpp"
#include "gpu_test.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

TEST_F(GpuTest, TenThousandFramesGrowNothing) {
    const uint32_t frames =
        std::getenv("KOMOREBI_SOAK_FRAMES") ? uint32_t(std::atoi(std::getenv("KOMOREBI_SOAK_FRAMES"))) : 10000u;
    scene::TreeParams p = scene::tree_preset("birch");
    p.leaves = 400;
    const scene::Scene tree = scene::procedural_tree(p, 9u);
    const sun::Shape shape = sun::Shape::create({});
    test::FrameDriver driver(*ctx, tree, shape, {0, 0, 0});
    driver.set_view(16);

    DappledSettings s;
    s.receivers = {-1, -1, 1, 1};
    s.ground_texel = 2.0 / 8;
    s.sun_map_size = 24;
    s.skip_unneeded = false;
    const WindSettings wind;
    const double suns[4][2] = {{60, 180}, {45, 120}, {75, 250}, {30, 200}};

    ASSERT_GE(frames, 2000u) << "KOMOREBI_SOAK_FRAMES: at least two checkpoints of 1000 frames";
    const uint32_t checkpoint = 1000; // a multiple of 4 x 250: every checkpoint has the same sun
    std::vector<vk::MemoryAllocationCounts> counts;
    std::vector<long> rss;
    size_t bad_frames = 0;
    const auto start = std::chrono::steady_clock::now();
    for (uint32_t f = 0; f < frames; ++f) {
        s.sun_elevation_deg = suns[(f / 250) % 4][0];
        s.sun_azimuth_deg = suns[(f / 250) % 4][1];
        s.wind = make_wind_gpu(wind, f / 60.0);
        const bool check = f % checkpoint == checkpoint - 1;
        const test::FrameOutputs out = driver.run(s, 8, 8, check);
        if (check) {
            test::expect_invariants(out, "frame " + std::to_string(f));
            counts.push_back(vk::memory_allocation_counts());
            rss.push_back(test::proc_status_kb("VmRSS"));
        }
        for (float v : out.ground.values)
            bad_frames += std::isfinite(v) && v >= 0 && v <= 1 ? 0 : 1;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(counts.empty());
    std::printf("[ measured ] soak: %u frames in %.1f s (%.2f ms a frame), validation %s; live device-memory "
                "allocations at the checkpoints:",
                frames, seconds, 1e3 * seconds / frames,
                ctx->validation() == vk::Validation::Sync ? "sync"
                : ctx->validation() == vk::Validation::On ? "on"
                                                          : "off");
    for (const auto& c : counts)
        std::printf(" %lld", static_cast<long long>(c.live));
    std::printf(" (allocations made in all: %lld); VmRSS MiB:", static_cast<long long>(counts.back().total));
    for (long r : rss)
        std::printf(" %.1f", double(r) / 1024.0);
    std::printf("\n");
    EXPECT_EQ(bad_frames, 0u);
    for (size_t i = 1; i < counts.size(); ++i) {
        EXPECT_EQ(counts[i].live, counts[0].live) << "checkpoint " << i;
    }
    EXPECT_GT(counts.back().total, counts.front().total) << "the transients were rebuilt when the sun moved";
    // After the first checkpoint the caches are warm; 4 MiB covers allocator noise. The
    // validation layers keep bookkeeping of their own that grows with the passes recorded
    // (measured: 3 MiB per 1000 frames of the 4-level view, with or without synchronization
    // validation), so resident memory is checked in the run without them
    // (stress.soak_without_validation), the allocation counts and messages in this one.
    if (rss.size() >= 3 && ctx->validation() == vk::Validation::Off) {
        EXPECT_LE(rss.back() - rss[1], 4 * 1024) << "resident memory grew";
    }
}
