// Every method answers for receivers off the ground at their own height: a table top 0.76 m
// high in the maple's shade, the side of a crate facing the sun and the trunk, each method's
// V per pixel against the Embree reference. hard is a hard shadow at the receiver's own
// height, pcss its blocker search and filter with the user's taps, sat, separable and brute
// layered's height slabs on level 0 (sat per slab: layered with one slab is sat), and each
// level names what it ran (DappledFrame::off_ground).

#include "gpu_test.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "maple_scene.hpp"
#include "view_comparison.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>
#include <string>

using namespace kmr;
using namespace kmr::test;

namespace {

scene::Scene maple_table_and_crate() {
    scene::Scene s = maple_on_ground();
    s.append(scene::box({-0.5, 0.74, -1.5}, {0.6, 0.02, 0.4}, "table_top"));
    s.append(scene::box({1.0, 0.5, -1.0}, {0.3, 0.5, 0.3}, "crate"));
    return s;
}

bool on_table_top(const glm::dvec3& p) {
    return std::abs(p.y - 0.76) < 2e-3 && p.x < 0.2;
}
/// The crate's side facing the sun, 2 mm or more inside its edges (TableTopAndBoxSideUnderATree).
bool on_crate_side(const glm::dvec3& p) {
    return std::abs(p.z + 0.7) < 2e-3 && p.x > 0.702 && p.x < 1.298 && p.y > 0.01 && p.y < 0.998;
}
/// The maple's trunk (0.18 m at its base) below the crown's lowest branches, on its side
/// facing the sun (n.L > 0.3): at the terminator V flips with the normal the depth buffer
/// gives, which no method decides.
bool on_trunks_sunny_side(const glm::dvec3& p) {
    const glm::dvec3 L = sun::make_sun_frame(60, 180).L;
    const glm::dvec3 n = glm::normalize(glm::dvec3(p.x, 0.0, p.z));
    return std::hypot(p.x, p.z) < 0.22 && p.y > 0.05 && p.y < 2.5 && glm::dot(n, L) > 0.3;
}

struct MethodCase {
    KernelMethod method;
    const char* off_ground; ///< the start of what level 0 names
    /// The truth it answers to: hard is a hard shadow at the receiver's height, the others
    /// the sun's disk.
    double truth_radius_deg;
    double table_rmse, side_rmse, trunk_rmse, energy;
};

class OffGroundMethods : public GpuTest, public ::testing::WithParamInterface<MethodCase> {};

TEST_P(OffGroundMethods, ReceiversOffTheGroundMatchTheReference) {
    const MethodCase& m = GetParam();
    const scene::Scene s = maple_table_and_crate();
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    ViewSetup setup;
    setup.camera = eye_level_under_maple();
    setup.method = m.method;
    const ViewPixels view = render_view(renderer, setup);
    ASSERT_FALSE(view.frame.levels.empty());
    const DappledFrame& level0 = view.frame.levels.front();
    EXPECT_EQ(level0.off_ground.name.rfind(m.off_ground, 0), 0u) << level0.off_ground.name;

    const sun::Shape truth = sun::Shape::disk(m.truth_radius_deg);
    auto compare = [&](const char* what, const std::function<bool(const glm::dvec3&)>& select) {
        const Comparison c = compare_with_reference(s, view, setup, select, 0.0, 0.0, 5, truth);
        print((std::string(kernel_method_name(m.method)) + ", " + what).c_str(), c);
        return c;
    };
    const Comparison top = compare("table top 0.76 m", on_table_top);
    const Comparison side = compare("crate side facing the sun", on_crate_side);
    const Comparison trunk = compare("trunk's sunny side", on_trunks_sunny_side);
    ASSERT_GT(top.pixels, 100u);
    ASSERT_GT(side.pixels, 50u);
    ASSERT_GT(trunk.pixels, 50u);
    EXPECT_LT(top.rmse, m.table_rmse);
    EXPECT_LT(side.rmse, m.side_rmse);
    EXPECT_LT(trunk.rmse, m.trunk_rmse);
    EXPECT_NEAR(top.mean, top.mean_ref, m.energy) << "energy";
    EXPECT_NEAR(side.mean, side.mean_ref, m.energy) << "energy";
    EXPECT_NEAR(trunk.mean, trunk.mean_ref, m.energy) << "energy";
}

// Bounds a little above what each measured (table top, crate side, trunk; mean V against
// the reference's): hard 0.153 / 0.232 / 0.212 against a point sun's truth (a 9.6 mm texel
// blurs leaf shadows' edges that the point sun keeps sharp), 0.023 / 0.058 / 0.051 too
// dark; pcss 0.067 / 0.082 / 0.082, 0.029 / 0.057 / 0.048 too dark (one distance for the
// whole canopy above the receiver, and the sun map's T counts every caster on the ray once
// one lies above it); sat and separable 0.022 / 0.019 / 0.020 and auto (layered, on a
// 2x finer map) 0.018 / 0.015 / 0.016, within 0.003 in energy: the height slabs.
INSTANTIATE_TEST_SUITE_P(
    EachMethod, OffGroundMethods,
    ::testing::Values(MethodCase{KernelMethod::Hard, "hard", 1e-3, 0.17, 0.25, 0.23, 0.07},
                      MethodCase{KernelMethod::Pcss, "pcss", 0.2666, 0.075, 0.09, 0.09, 0.065},
                      MethodCase{KernelMethod::Sat, "height slabs", 0.2666, 0.025, 0.022, 0.023, 0.01},
                      MethodCase{KernelMethod::Separable, "height slabs", 0.2666, 0.025, 0.022, 0.023, 0.01},
                      MethodCase{KernelMethod::Auto, "height slabs", 0.2666, 0.02, 0.017, 0.018, 0.01}),
    [](const ::testing::TestParamInfo<MethodCase>& param) {
        return std::string(kernel_method_name(param.param.method));
    });

} // namespace
