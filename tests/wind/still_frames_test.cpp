// Whole frames through kmr::HeadlessRenderer: with the wind at strength 0 and a still
// sun, consecutive frames' ground visibility maps are bit-for-bit identical; with a
// breeze they differ (the light flickers).

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"

#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>

namespace kmr {
namespace {

class StillFrames : public test::GpuTest {
  protected:
    /// Ground visibility under a small birch at wind time `seconds`.
    FloatImage ground_at(HeadlessRenderer& renderer, const WindSettings& wind, double seconds) {
        HeadlessRequest r;
        r.settings.sun_elevation_deg = 60.0;
        r.settings.sun_azimuth_deg = 180.0;
        r.settings.receivers = {-1.5, -5.5, 1.5, -2.5}; // the crown's shadow, north of the tree
        r.settings.ground_texel = 3.0 / 96.0;
        r.settings.wind = make_wind_gpu(wind, seconds);
        r.ground_width = r.ground_height = 96;
        return renderer.run(r).ground;
    }
    static scene::Scene small_birch() {
        scene::TreeParams p = scene::tree_preset("birch");
        p.leaves = 4000;
        scene::Scene s = scene::ground_plane(8.0f);
        s.append(scene::procedural_tree(p, 11u));
        return s;
    }
};

size_t differing(const FloatImage& a, const FloatImage& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        n += std::memcmp(&a.values[i], &b.values[i], sizeof(float)) != 0;
    return n;
}

TEST_F(StillFrames, StillAirGivesIdenticalFramesABreezeDoesNot) {
    const scene::Scene scene = small_birch();
    HeadlessRenderer renderer(*ctx, scene, sun::Shape::disk(), glm::dvec3(0.0, 0.0, -4.0));
    WindSettings still;
    still.strength = 0.0;
    const FloatImage a = ground_at(renderer, still, 10.0);
    const FloatImage b = ground_at(renderer, still, 10.0 + 1.0 / 60.0);
    ASSERT_EQ(a.values.size(), 96u * 96u);
    ASSERT_EQ(b.values.size(), a.values.size());
    EXPECT_EQ(differing(a, b), 0u) << "still air must give bit-identical frames";

    double lit = 0.0;
    for (float v : a.values)
        lit += v;
    ASSERT_GT(lit, 0.02 * double(a.values.size())) << "some light should come through the crown";
    ASSERT_LT(lit, 0.98 * double(a.values.size())) << "and some should be blocked";

    WindSettings breeze;
    breeze.strength = 1.0;
    const FloatImage c = ground_at(renderer, breeze, 10.0);
    const FloatImage d = ground_at(renderer, breeze, 10.0 + 1.0 / 60.0);
    std::printf("lit %.1f %%, breeze: %zu of %zu pixels change in one frame\n", 100.0 * lit / double(a.values.size()),
                differing(c, d), c.values.size());
    EXPECT_GT(differing(c, d), a.values.size() / 100) << "a breeze should move the spots from one frame to the next";
    EXPECT_GT(differing(a, c), 0u);
}

} // namespace
} // namespace kmr
