// A wind frame graded against the truth at its own time: the Embree reference traced through
// the casters posed by the same wind model the shaders use (posed_in_wind), so a frame with
// the wind blowing is judged as a still frame is against the still truth. Graded against the
// still truth instead, the same frame is off by the leaves' motion: the pose is what the
// comparison stands on.

#include "gpu_test.hpp"
#include "maple_scene.hpp"
#include "view_comparison.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace kmr;
using namespace kmr::test;

namespace {

bool on_ground(const glm::dvec3& p) {
    return std::abs(p.y) < 2e-3;
}

} // namespace

TEST_F(GpuTest, AWindFrameMatchesTheTruthAtItsOwnTimeAsAStillFrameMatchesTheStillTruth) {
    const scene::Scene s = maple_on_ground();
    ViewSetup still;
    still.camera = eye_level_under_maple();
    const Comparison c_still = compare_with_reference(s, render_view(*ctx, s, still), still, on_ground);
    print("still frame against the still truth", c_still);

    ViewSetup windy = still;
    WindSettings breeze;
    breeze.strength = 1.5;
    windy.wind = make_wind_gpu(breeze, 20.0);
    const ViewPixels frame = render_view(*ctx, s, windy);
    const Comparison c_wind = compare_with_reference(s, frame, windy, on_ground);
    print("wind frame (t = 20 s) against the truth at t = 20 s", c_wind);
    const Comparison c_stale = compare_with_reference(s, frame, still, on_ground);
    print("the same wind frame against the still truth", c_stale);

    ASSERT_GT(c_wind.pixels, 2000u);
    EXPECT_LT(c_wind.rmse, 0.02);
    EXPECT_LE(c_wind.rmse, 1.25 * c_still.rmse + 0.002) << "the wind frame is as accurate as a still one";
    EXPECT_NEAR(c_wind.mean, c_wind.mean_ref, 0.01) << "energy";
    EXPECT_GT(c_stale.rmse, 2.0 * c_wind.rmse) << "the leaves' motion shows against the still truth";
}
