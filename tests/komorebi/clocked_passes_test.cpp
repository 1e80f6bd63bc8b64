// Timing every pass by the CPU clock (HeadlessRequest::clock_passes, one submission a
// pass; lavapipe's timestamps miss compute dispatches) changes what the frame computes in
// nothing and times each pass the graph ran.

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "maple_scene.hpp"

#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

TEST_F(GpuTest, ClockedPassesGiveTheSameMaskAndTimeEveryPass) {
    const scene::Scene s = kmr::test::maple_on_ground();
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    HeadlessRequest r;
    r.view_width = 160;
    r.view_height = 90;
    r.view_visibility = true;
    r.camera = kmr::test::eye_level_under_maple();
    const HeadlessResult plain = renderer.run(r);
    r.clock_passes = true;
    const HeadlessResult clocked = renderer.run(r);
    EXPECT_EQ(plain.view_visibility.values, clocked.view_visibility.values);
    EXPECT_EQ(plain.rgba, clocked.rgba);

    // Every category of the graph has its clock time, and together they fit in the frame.
    const profile::FrameProfile& p = clocked.profile;
    double sum = 0.0;
    for (const char* category : {"sun", "kernel", "view_depth", "view_visibility", "lighting"}) {
        const profile::Stats stats = p.pass(category);
        EXPECT_GT(stats.median, 0.0) << category;
        sum += stats.median;
    }
    EXPECT_LE(sum, p.cpu().median);
}
