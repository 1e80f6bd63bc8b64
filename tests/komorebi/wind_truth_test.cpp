// A wind frame graded against the truth at its own time: the Embree reference traced through
// the casters posed by the same wind model the shaders use (posed_in_wind), so a frame with
// the wind blowing is judged as a still frame is against the still truth. Graded against the
// still truth instead, the same frame is off by the leaves' motion: the pose is what the
// comparison stands on.

#include "gpu_test.hpp"
#include "komorebi/scene/gltf.hpp"
#include "maple_scene.hpp"
#include "view_comparison.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace kmr;
using namespace kmr::test;

namespace {

bool on_ground(const glm::dvec3& p) {
    return std::abs(p.y) < 2e-3;
}

/// A card-built oak as another tool would export it (no wind attributes), loaded back with
/// load_gltf's options, on a ground plane.
scene::Scene exported_card_oak_on_ground(const scene::GltfLoadOptions& options) {
    scene::TreeParams p = scene::tree_preset("oak_cards");
    p.sprigs = 400;
    p.sprig_texture_size = 64;
    scene::Scene tree = scene::procedural_tree(p, 5u);
    for (scene::Mesh& m : tree.meshes)
        m.wind.clear();
    const std::string path = (std::filesystem::temp_directory_path() / "komorebi_exported_card_oak.glb").string();
    scene::save_gltf(tree, path);
    scene::Scene s = scene::load_gltf(path, nullptr, options);
    s.append(scene::ground_plane(25));
    return s;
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

TEST_F(GpuTest, AnExportedCardTreeWithoutWindDataFlickersInTheWindAndStandsStillWithDerivationOff) {
    ViewSetup setup;
    setup.width = 640, setup.height = 360;
    setup.camera.position = {3.0, 1.6, 3.0};
    setup.camera.target = {-1.0, 0.0, -7.0};
    WindSettings breeze;
    const WindGpu at_20 = make_wind_gpu(breeze, 20.0), at_21 = make_wind_gpu(breeze, 21.5);

    const scene::Scene derived = exported_card_oak_on_ground({});
    setup.wind = at_20;
    const ViewPixels a = render_view(*ctx, derived, setup);
    setup.wind = at_21;
    const ViewPixels b = render_view(*ctx, derived, setup);
    size_t ground = 0, changed = 0;
    for (size_t i = 0; i < a.v.size(); ++i)
        if (a.surface(i) && on_ground(a.position(i))) ++ground, changed += std::abs(a.v[i] - b.v[i]) > 0.05f;
    ASSERT_GT(ground, 10000u);
    std::printf("derived wind: %.1f %% of %zu ground pixels change by more than 0.05 in 1.5 s\n",
                100.0 * double(changed) / double(ground), ground);
    EXPECT_GT(changed, ground / 50) << "the sun spots move";
    const Comparison c = compare_with_reference(derived, b, setup, on_ground);
    print("derived wind frame (t = 21.5 s) against the truth at its time", c);
    EXPECT_LT(c.rmse, 0.03) << "the module and the reference pose the derived data alike";

    const scene::Scene still = exported_card_oak_on_ground({.derive_wind = false});
    setup.wind = at_20;
    const ViewPixels s20 = render_view(*ctx, still, setup);
    setup.wind = at_21;
    const ViewPixels s21 = render_view(*ctx, still, setup);
    EXPECT_EQ(s20.v, s21.v) << "casters without wind data stand still bit for bit";
}
