// A view level computed for one frame only runs its kernel on the tiles the view's ground
// pixels read (ViewTilesPass): the mask is the one a level computed over its whole map
// gives, bit for bit, while a large share of the map is left unseen. Levels kept for later
// frames (still wind, CascadeOptions::level_cache), and any level with
// CascadeOptions::skip_unseen_tiles off, are computed in full.

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "maple_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;
using kmr::test::maple_on_ground;

namespace {

HeadlessRequest eye_level_request(KernelMethod method) {
    HeadlessRequest r = kmr::test::eye_level_mask_request(320, 180);
    r.settings.method = method;
    r.count_tiles = true;
    return r;
}

float largest_difference(const HeadlessResult& a, const HeadlessResult& b) {
    float worst = 0.0f;
    for (size_t i = 0; i < a.view_visibility.values.size(); ++i)
        worst = std::max(worst, std::abs(a.view_visibility.values[i] - b.view_visibility.values[i]));
    return worst;
}

bool has_pass(const HeadlessResult& r, const std::string& name) {
    return r.graph_text.find("] " + name + " ") != std::string::npos;
}

} // namespace

TEST_F(GpuTest, TilesTheViewDoesNotReadAreSkippedAndChangeNothing) {
    const scene::Scene s = maple_on_ground();
    for (KernelMethod method : {KernelMethod::Sat, KernelMethod::Layered, KernelMethod::Auto}) {
        SCOPED_TRACE(kernel_method_name(method));
        HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
        // Kept for later frames: every tile computed.
        HeadlessRequest r = eye_level_request(method);
        r.reuse_unchanged = true;
        const HeadlessResult whole = renderer.run(r);
        EXPECT_FALSE(has_pass(whole, "view_tiles")) << whole.graph_text;
        EXPECT_EQ(whole.tiles.unseen, 0u);

        // Computed for this frame alone: only the tiles the view reads.
        r.reuse_unchanged = false;
        const HeadlessResult seen = renderer.run(r);
        ASSERT_TRUE(has_pass(seen, "view_tiles")) << seen.graph_text;
        EXPECT_EQ(seen.view.levels_reused, 0u);
        EXPECT_EQ(largest_difference(whole, seen), 0.0f) << "the view reads no tile it skipped";
        std::printf("%s: level 0 tiles unseen %.0f %%\n", kernel_method_name(method),
                    seen.tiles.total() ? 100.0 * double(seen.tiles.unseen) / double(seen.tiles.total()) : 0.0);
        // Asked to compute every tile (a host's forward shading beyond this depth): no marks.
        HeadlessRequest every = r;
        every.cascades.skip_unseen_tiles = false;
        const HeadlessResult all = renderer.run(every);
        EXPECT_FALSE(has_pass(all, "view_tiles")) << all.graph_text;
        EXPECT_EQ(all.tiles.unseen, 0u);
        EXPECT_EQ(largest_difference(whole, all), 0.0f);
        if (method == KernelMethod::Sat) { // level 0's classes: sat keeps them in DappledFrame::tiles
            ASSERT_GT(seen.tiles.total(), 0u);
            EXPECT_GT(double(seen.tiles.unseen) / double(seen.tiles.total()), 0.25)
                << "unseen " << seen.tiles.unseen << " of " << seen.tiles.total();
            EXPECT_GT(seen.tiles.mixed, 0u);
        }
    }
}
