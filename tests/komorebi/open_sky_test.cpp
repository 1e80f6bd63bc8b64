// V = 1.0 exactly under an open sky and V = 0 under an opaque plate, for every method.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"

#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

class OpenSky : public GpuTest, public ::testing::WithParamInterface<KernelMethod> {};

TEST_P(OpenSky, VisibilityIsExactlyOne) {
    // A caster far to the side: it is in the scene but shadows none of the receivers.
    scene::Scene s = scene::box({40, 3, 40}, {0.5, 0.5, 0.5});
    test::GroundRequest q;
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 64;
    q.method = GetParam();
    for (double e : {90.0, 35.0}) {
        q.elevation = e;
        FloatImage v = test::render_ground(*ctx, s, q);
        for (float x : v.values)
            ASSERT_EQ(x, 1.0f) << "elevation " << e;
    }
}

TEST_P(OpenSky, OpaquePlateGivesZeroBeneath) {
    scene::Scene s = scene::box({0, 2, 0}, {3, 0.02, 3});
    test::GroundRequest q;
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 64;
    q.method = GetParam();
    FloatImage v = test::render_ground(*ctx, s, q);
    for (float x : v.values)
        ASSERT_EQ(x, 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Methods, OpenSky, ::testing::Values(KernelMethod::Brute, KernelMethod::Sat),
                         [](const auto& p) { return std::string(kernel_method_name(p.param)); });

TEST_F(GpuTest, SunBelowTheHorizonGivesZeroAndSkipsThePasses) {
    scene::Scene s = scene::box({0, 2, 0}, {0.2, 0.02, 0.2});
    test::GroundRequest q;
    q.rect = {-1, -1, 1, 1};
    q.width = q.height = 32;
    for (double e : {0.0, -5.0}) {
        q.elevation = e;
        DappledFrame frame;
        std::string graph;
        FloatImage v = test::render_ground(*ctx, s, q, &frame, &graph);
        EXPECT_FALSE(frame.active);
        EXPECT_EQ(graph.find("sun"), std::string::npos) << graph;
        EXPECT_EQ(graph.find("kernel"), std::string::npos) << graph;
        for (float x : v.values)
            ASSERT_EQ(x, 0.0f);
    }
}
