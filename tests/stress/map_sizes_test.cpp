// Map sizes from 1x1 to the device's maximum 2D image size (maxImageDimension2D: 16384 on
// lavapipe), square and not: ground maps and sun maps at both ends keep the invariants, and
// one texel past the limit is a clear kmr::RuntimeError naming the image and the limit,
// not a validation error or a crash. The maximum is tested on one long side (16384 x 1
// ground, a 16384-texel-wide sun map over a thin strip), which keeps memory in the
// hundreds of MiB where a 16384^2 float map would need 1 GiB per image.

#include "frame_driver.hpp"
#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"

#include <cstdio>
#include <gtest/gtest.h>
#include <string>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

DappledSettings zenith(GroundRect rect, double ground_texel) {
    DappledSettings s;
    s.sun_elevation_deg = 90;
    s.sun_azimuth_deg = 0;
    s.receivers = rect;
    s.ground_texel = ground_texel;
    s.skip_unneeded = false;
    return s;
}

/// A 30 %-open mask of 1 cm cells, 1 m up.
const scene::Scene& mask() {
    static const scene::Scene m = scene::random_mask_plate(1.0f, 1.0f, 0.3f, 0.01f, 5u);
    return m;
}

} // namespace

TEST_F(GpuTest, SmallAndNonSquareMaps) {
    const sun::Shape shape = sun::Shape::create({});
    test::FrameDriver driver(*ctx, mask(), shape, {0, 0, 0});
    struct Case {
        uint32_t w, h, sun_map;
    };
    for (const Case& c : {Case{1, 1, 0}, Case{1, 1, 1}, Case{1, 1, 2}, Case{1, 9, 0}, Case{9, 1, 3}, Case{3, 200, 0},
                          Case{200, 3, 0}, Case{64, 64, 1}, Case{37, 5, 7}}) {
        DappledSettings s = zenith({-0.3, -0.2, 0.3, 0.2}, 0.6 / c.w);
        s.sun_map_size = c.sun_map;
        const test::FrameOutputs out = driver.run(s, c.w, c.h);
        const std::string what = "ground " + std::to_string(c.w) + "x" + std::to_string(c.h) + ", sun map " +
                                 std::to_string(out.frame.ls.width) + "x" + std::to_string(out.frame.ls.height);
        ASSERT_TRUE(out.frame.active) << what;
        ASSERT_EQ(out.ground.values.size(), size_t(c.w) * c.h) << what;
        test::expect_invariants(out, what);
        // A forced size N gives N texels, or N + 1 when snapping the corner to whole texels
        // needs one more, as light_space.hpp says (measured: 1 -> 2, 3 -> 4, 7 -> 8).
        if (c.sun_map) {
            EXPECT_LE(std::max(out.frame.ls.width, out.frame.ls.height), c.sun_map + 1) << what;
        }
        std::printf("[ measured ] %s: mean V %.4f\n", what.c_str(), test::mean(out.ground.values));
    }
}

TEST_F(GpuTest, MapsAtTheDeviceMaximumAndOnePast) {
    const uint32_t max = ctx->properties().limits.maxImageDimension2D;
    std::printf("[ measured ] %s: maxImageDimension2D %u\n", ctx->device_info().name.c_str(), max);
    const sun::Shape shape = sun::Shape::create({});

    // Ground: max x 1 over a 2 m strip.
    {
        test::FrameDriver driver(*ctx, mask(), shape, {0, 0, 0});
        DappledSettings s = zenith({-0.8, -0.001, 0.8, 0.001}, 1.6 / max);
        s.sun_map_size = 512;
        const test::FrameOutputs out = driver.run(s, max, 1);
        test::expect_invariants(out, "ground at the maximum");
        const double m = test::mean(out.ground.values);
        std::printf("[ measured ] ground %ux1: mean V %.4f\n", max, m);
        EXPECT_NEAR(m, 0.3, 0.1) << "a 30 %-open mask";
        try {
            driver.run(s, max + 1, 1);
            ADD_FAILURE() << "a ground map one texel past the maximum was accepted";
        } catch (const RuntimeError& e) {
            std::printf("[ measured ] ground %ux1: %s\n", max + 1, e.what());
            EXPECT_NE(std::string(e.what()).find(std::to_string(max)), std::string::npos) << e.what();
        }
    }
    // Sun map: the longer side forced to the maximum over a thin strip, then one past.
    {
        test::FrameDriver driver(*ctx, mask(), shape, {0, 0, 0});
        DappledSettings s = zenith({-0.8, -0.002, 0.8, 0.002}, 1.6 / 64);
        s.max_sun_map_size = max;
        s.sun_map_size = max;
        const test::FrameOutputs out = driver.run(s, 64, 1);
        std::printf("[ measured ] sun map %ux%u, texel %.3g mm, kernel %.2f texels\n", out.frame.ls.width,
                    out.frame.ls.height, out.frame.ls.texel * 1e3, out.frame.ls.max_kernel_radius_texels);
        EXPECT_EQ(std::max(out.frame.ls.width, out.frame.ls.height), max);
        test::expect_invariants(out, "sun map at the maximum");
        s.max_sun_map_size = max + 1;
        s.sun_map_size = max + 1;
        try {
            const test::FrameOutputs past = driver.run(s, 64, 1);
            // A fit that keeps the map within the device's limit is also acceptable.
            EXPECT_LE(std::max(past.frame.ls.width, past.frame.ls.height), max);
        } catch (const RuntimeError& e) {
            std::printf("[ measured ] sun map of %u: %s\n", max + 1, e.what());
            EXPECT_NE(std::string(e.what()).find(std::to_string(max)), std::string::npos) << e.what();
        }
    }
}
