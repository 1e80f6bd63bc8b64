// The module's mask beside an engine's own shadow maps. The documented split: the foliage is
// the module's casters and is left out of the engine's shadow maps; buildings, walls and
// props stay in the engine's maps (hard shadows the maps resolve well). The sun's light is
// then E * V_komorebi * S_engine, each occluder counted once. Graded against the ray-traced
// truth of the whole scene; the engine's map is stood in for by a hard shadow ray (what a
// shadow map with a fine texel gives), and the mistake the guide warns against (the foliage in
// both) darkens the shade twice.

#include "gpu_test.hpp"
#include "komorebi/reference/reference.hpp"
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

/// A low wall west of the spot the camera looks at, running north-south: with the sun in the
/// west its shadow falls east across the ground in view, partly into the maple's shade.
scene::Scene wall() {
    return scene::box({-2.4f, 0.6f, -2.5f}, {0.1f, 0.6f, 1.5f}, "wall");
}

/// `frame` with each sampled pixel's V multiplied by the engine's shadow there: a hard ray
/// toward the sun's centre through `engine_casters` (the pixels compare_with_reference reads:
/// every 5th of every 5th row).
ViewPixels times_engine_shadow(ViewPixels frame, const scene::Scene& engine_casters, const ViewSetup& setup) {
    const reference::ReferenceScene engine(engine_casters);
    const sun::SunFrame sun = sun::make_sun_frame(setup.elevation, setup.azimuth);
    for (size_t i = 0; i < frame.v.size(); ++i) {
        if ((i % frame.width) % 5 != 0 || (i / frame.width) % 5 != 0 || !frame.surface(i)) continue;
        frame.v[i] *= engine.transmittance(frame.position(i) + 2e-3 * sun.L, sun.L);
    }
    return frame;
}

} // namespace

TEST_F(GpuTest, TheMaskBesideAnEnginesShadowMapsCountsEachOccluderOnce) {
    scene::Scene whole = maple_on_ground();
    whole.append(wall());
    ViewSetup setup;
    setup.camera = eye_level_under_maple();
    setup.azimuth = 260; // the sun in the west, 60 degrees up
    const Comparison all_in_module = compare_with_reference(whole, render_view(*ctx, whole, setup), setup, on_ground);
    print("every caster in the module", all_in_module);

    // The split: the module's casters are the maple, the engine's map holds the wall, which
    // the view still shows (in the host's depth buffer: a receiver the module does not cast).
    scene::Scene foliage = maple_on_ground();
    scene::Scene seen_wall = wall();
    seen_wall.meshes.front().casts = false;
    foliage.append(seen_wall);
    const ViewPixels module_foliage = render_view(*ctx, foliage, setup);
    const Comparison split =
        compare_with_reference(whole, times_engine_shadow(module_foliage, wall(), setup), setup, on_ground);
    print("the module's foliage times the engine's wall", split);

    const Comparison no_engine = compare_with_reference(whole, module_foliage, setup, on_ground);
    print("the module's foliage alone (the wall's shadow missing)", no_engine);

    // The mistake: the engine's map holds the maple too, so its shade is darkened twice.
    scene::Scene engine_both = maple_on_ground();
    engine_both.append(wall());
    const Comparison twice =
        compare_with_reference(whole, times_engine_shadow(module_foliage, engine_both, setup), setup, on_ground);
    print("the foliage in both (darkened twice)", twice);

    ASSERT_GT(split.pixels, 2000u);
    EXPECT_LE(split.rmse, 1.25 * all_in_module.rmse + 0.003) << "as accurate as the module alone";
    EXPECT_NEAR(split.mean, split.mean_ref, 0.01) << "energy";
    EXPECT_GT(no_engine.rmse, 2.0 * split.rmse) << "the wall's shadow lies in the view";
    EXPECT_GT(twice.rmse, 2.0 * split.rmse) << "counting the foliage twice shows";
    EXPECT_LT(twice.mean, twice.mean_ref - 0.02) << "and darkens";
}
