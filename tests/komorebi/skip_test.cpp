// What a scene does not need is skipped, and the picture does not change: each rule's
// passes are absent from the compiled graph, and the ground map equals the one computed
// with the rules off (DappledSettings::skip_unneeded = false).

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "passes/sun_kernel_pass.hpp"

#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

struct SkipRun {
    FloatImage v;
    DappledFrame frame;
    std::string graph;
    TileCounts tiles;
};

SkipRun run(const vk::Context& ctx, const scene::Scene& s, test::GroundRequest q, bool skip) {
    q.skip_unneeded = skip;
    SkipRun r;
    r.v = test::render_ground(ctx, s, q, &r.frame, &r.graph, &r.tiles);
    return r;
}

double max_difference(const FloatImage& a, const FloatImage& b) {
    double d = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        d = std::max(d, double(std::abs(a.values[i] - b.values[i])));
    return d;
}

} // namespace

TEST_F(GpuTest, NoCasterInTheWaySkipsBothPasses) {
    // The receivers look at the sun past a tree that stands behind them.
    scene::Scene s = scene::box({0, 1.5, 6}, {0.5, 1.5, 0.5}); // south of the receivers
    test::GroundRequest q;
    q.elevation = 50;
    q.azimuth = 0; // the sun in the north: the box's shadow falls south, away from them
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 48;
    const SkipRun skipped = run(*ctx, s, q, true), full = run(*ctx, s, q, false);
    EXPECT_FALSE(skipped.frame.active);
    EXPECT_EQ(skipped.frame.skipped, "no caster between the sun and the receivers");
    EXPECT_EQ(skipped.graph.find("sun"), std::string::npos) << skipped.graph;
    EXPECT_EQ(skipped.graph.find("kernel"), std::string::npos);
    EXPECT_NE(full.graph.find("kernel."), std::string::npos) << "with the rules off the passes run";
    EXPECT_EQ(max_difference(skipped.v, full.v), 0.0);
    for (float v : skipped.v.values)
        ASSERT_EQ(v, 1.0f);
}

TEST_F(GpuTest, CastersOutsideTheLightVolumeAreNotDrawn) {
    scene::Scene s = scene::pinhole_plate(2.0f, 0.5f, {scene::HoleShape::Square, 0.004f, 0, 0});
    s.append(scene::box({30, 1, 30}, {0.5, 1, 0.5}, "far")); // beside the light volume
    s.append(scene::box({-30, 1, 5}, {0.5, 1, 0.5}, "far2"));
    test::GroundRequest q;
    q.rect = {-0.02, -0.02, 0.02, 0.02};
    q.width = q.height = 64;
    const SkipRun skipped = run(*ctx, s, q, true), full = run(*ctx, s, q, false);
    EXPECT_EQ(skipped.frame.casters_drawn, 1u);
    EXPECT_EQ(skipped.frame.casters_culled, 2u);
    EXPECT_EQ(full.frame.casters_drawn, 3u);
    EXPECT_EQ(max_difference(skipped.v, full.v), 0.0);
}

TEST_F(GpuTest, KernelsUnderHalfATexelGiveTheHardShadowWithoutConvolution) {
    scene::Scene s = scene::pinhole_plate(2.0f, 0.5f, {scene::HoleShape::Square, 0.02f, 0, 0});
    test::GroundRequest q;
    q.shape.radius_deg = 0.002; // r = 2 m x 3.5e-5 = 0.07 mm, under half a 0.8 mm texel
    q.rect = {-0.03, -0.03, 0.03, 0.03};
    q.width = q.height = 72;
    q.sun_map_size = 72; // automatic, a ground map's texel would resolve even this sun image 8x
    q.method = KernelMethod::Sat;
    const SkipRun skipped = run(*ctx, s, q, true), full = run(*ctx, s, q, false);
    ASSERT_LT(skipped.frame.ls.max_kernel_radius_texels, 0.5);
    EXPECT_NE(skipped.graph.find("kernel.hard"), std::string::npos) << skipped.graph;
    EXPECT_EQ(skipped.graph.find("kernel.sat_rows"), std::string::npos);
    EXPECT_NE(full.graph.find("kernel.sat_rows"), std::string::npos);
    // The sat shader answers radii under half a texel with T itself too: identical.
    EXPECT_EQ(max_difference(skipped.v, full.v), 0.0);
    // And it is the hole's hard shadow: open where the ray passes the hole.
    double open = 0;
    for (float v : skipped.v.values)
        open += v;
    const double area = open * (q.rect.width() / q.width) * (q.rect.depth() / q.height);
    EXPECT_NEAR(area, 0.02 * 0.02, 0.02 * 0.02 * 0.1);
}

TEST_F(GpuTest, UniformTilesSkipTheKernelAndChangeNothing) {
    // A square plate 16 cm wide with a 2 cm hole, 2 m up, over a 24 cm square of ground:
    // open sky around the plate, opaque under it, and the sun image of the hole in the middle.
    // At 1.25 mm texels the kernel radius is 2 m tan(alpha) = 7.4 texels, so a tile's footprint
    // reaches ~10 texels past it: the band of mixed tiles along the plate's edge and around
    // the hole is 3-4 tiles wide, and about a quarter of the map is open, a third opaque.
    scene::Scene s = scene::pinhole_plate(2.0f, 0.08f, {scene::HoleShape::Circle, 0.02f, 0, 0});
    test::GroundRequest q;
    q.rect = {-0.12, -0.12, 0.12, 0.12};
    q.width = q.height = 192;
    for (KernelMethod method : {KernelMethod::Sat, KernelMethod::Brute}) {
        SCOPED_TRACE(kernel_method_name(method));
        q.method = method;
        const SkipRun skipped = run(*ctx, s, q, true), full = run(*ctx, s, q, false);
        ASSERT_TRUE(skipped.frame.tiles.valid());
        EXPECT_NE(skipped.graph.find("kernel.tiles"), std::string::npos) << skipped.graph;
        EXPECT_EQ(full.graph.find("kernel.tiles"), std::string::npos) << "with the rules off every tile runs";
        const TileCounts& t = skipped.tiles;
        const VkExtent2D grid = SunKernelPass::tile_grid(skipped.frame.ls);
        EXPECT_EQ(t.total(), uint64_t(grid.width) * grid.height);
        EXPECT_GT(t.open, t.total() / 8) << t.open << " open, " << t.opaque << " opaque, " << t.mixed << " mixed";
        EXPECT_GT(t.opaque, t.total() / 8);
        EXPECT_GT(t.mixed, 0u) << "the hole's and the plate edge's tiles need the kernel";
        // Exact: the skipped tiles hold the values the kernel computes there (T is 0 or 1 here,
        // so brute is exact too).
        EXPECT_EQ(max_difference(skipped.v, full.v), 0.0);
    }
}

TEST_F(GpuTest, TilesNextToAnOpeningAreNotSkipped) {
    // A wide kernel (sun radius 2 degrees: r = 2 m tan 2 deg = 7 cm = 56 texels) over a plate
    // with one hole: the hole lights a disk of radius ~8 cm, so every tile within that reach
    // of it must run the kernel, and V there is neither 0 nor 1 near the rim. Were the
    // footprint not grown by the kernel reach, those tiles would be called opaque.
    scene::Scene s = scene::pinhole_plate(2.0f, 0.5f, {scene::HoleShape::Circle, 0.02f, 0, 0});
    test::GroundRequest q;
    q.shape.radius_deg = 2.0;
    q.rect = {-0.16, -0.16, 0.16, 0.16};
    q.width = q.height = 128;
    q.method = KernelMethod::Sat;
    const SkipRun skipped = run(*ctx, s, q, true), full = run(*ctx, s, q, false);
    ASSERT_TRUE(skipped.frame.tiles.valid());
    EXPECT_GT(skipped.tiles.mixed, 0u);
    EXPECT_EQ(max_difference(skipped.v, full.v), 0.0);
    double lit = 0;
    for (float v : skipped.v.values)
        lit += v;
    EXPECT_GT(lit, 0.0) << "the spot is there";
}
