// Per-pixel visibility through the camera-centred cascades (view_visibility): each view
// pixel's V against the Embree reference at that pixel's own world position, for ground
// under a tree (alone and in the 150 m forest), a hillside, a table top and a box side; the
// pattern holds still while the camera moves; no seam at a level boundary; the same tree
// 5 km away gives the same mask.
// The errors are printed: they measure the method.

#include "gpu_test.hpp"
#include "komorebi/scene/procedural.hpp"
#include "maple_scene.hpp"
#include "scene_setup.hpp"
#include "view_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using namespace kmr::test;

namespace {

/// The default setup with the samples' eye-level camera in a crown's shade (the densest
/// crown's, or the copy nearest the centre for an instanced forest).
ViewSetup in_the_shade_of(const scene::Scene& s) {
    ViewSetup setup;
    setup.camera =
        samples::close_up_camera(samples::canopy_view(s, sun::make_sun_frame(setup.elevation, setup.azimuth)));
    return setup;
}

bool on_ground(const glm::dvec3& p) {
    return std::abs(p.y) < 2e-3;
}

/// Ground seen at eye level in a crown's shade: enough of it, dappled, and within 0.02 RMSE
/// of the reference with its energy.
void expect_shaded_ground_matches(const Comparison& c) {
    ASSERT_GT(c.pixels, 2000u) << "the view must see the shaded ground near the camera";
    EXPECT_GT(c.mean_ref, 0.05) << "some sun must come through";
    EXPECT_LT(c.mean_ref, 0.7) << "much of the ground seen must be in the crown's shade";
    EXPECT_LT(c.rmse, 0.02);
    EXPECT_NEAR(c.mean, c.mean_ref, 0.01) << "energy";
}

} // namespace

TEST_F(GpuTest, GroundUnderATreeAtEyeLevelMatchesTheReference) {
    const scene::Scene s = maple_on_ground();
    ViewSetup setup;
    setup.camera = eye_level_under_maple();
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison c = compare_with_reference(s, view, setup, on_ground);
    print("ground under the maple, eye level", c);
    expect_shaded_ground_matches(c);
}

TEST_F(GpuTest, GroundUnderATreeInTheForestMatchesTheReference) {
    // The 150 m forest (40 trees, its own ground mesh), at eye level in the shade of its
    // densest crown as the samples frame it: one sun map fitted to the whole forest gave
    // 141 mm texels there and no sun image; level 0 resolves them. Measured 0.0156.
    const scene::Scene s = scene::builtin_scene("forest");
    const ViewSetup setup = in_the_shade_of(s);
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison c = compare_with_reference(s, view, setup, on_ground);
    print("ground in the 150 m forest, eye level", c);
    expect_shaded_ground_matches(c);
}

TEST_F(GpuTest, GroundInAnInstancedForestOfCardBuiltOaksMatchesTheReference) {
    // 100 oaks built as game assets (2 600 crossed sprig cards each, one alpha texture) placed
    // as instances of four meshes over 100 m, at eye level in the shade of the oak nearest the
    // centre; the reference traces the same instances (Embree instancing) through the cards'
    // alpha texture.
    const scene::Scene s = scene::builtin_scene("forest:100,100");
    const ViewSetup setup = in_the_shade_of(s);
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison near = compare_with_reference(s, view, setup, on_ground, 2.0, 14.0);
    print("ground among 100 instanced card-built oaks, 2-14 m from the eye", near);
    // A closed canopy: the ground seen is deep shade (V 0.05) with a few bright spots.
    ASSERT_GT(near.pixels, 2000u);
    EXPECT_GT(near.mean_ref, 0.02) << "some sun must come through";
    EXPECT_LT(near.rmse, 0.02);
    EXPECT_NEAR(near.mean, near.mean_ref, 0.005) << "bias";
    const Comparison far = compare_with_reference(s, view, setup, on_ground, 14.0, 40.0);
    print("the same, 14-40 m", far);
    ASSERT_GT(far.pixels, 500u);
    EXPECT_LT(far.rmse, 0.03);
}

TEST_F(GpuTest, FarForestFloorIsAsDarkAsTheReferenceOnAverage) {
    // 4 900 instanced card-built oaks over 700 m, looking level from eye height near the
    // centre: the ground 100-300 m away lies past the last level (100 m), where the far field
    // gives the canopy's mean transmittance along the sun ray. The reference traces every
    // instance through the cards' alpha.
    const scene::Scene s = scene::builtin_scene("forest:4900,700");
    ViewSetup setup = in_the_shade_of(s);
    const glm::dvec3 eye = setup.camera.position;
    const glm::dvec3 ahead =
        glm::normalize(glm::dvec3(setup.camera.target.x - eye.x, 0.0, setup.camera.target.z - eye.z));
    setup.camera.target = eye + 20.0 * ahead - glm::dvec3(0.0, 0.5, 0.0);
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison mid = compare_with_reference(s, view, setup, on_ground, 40.0, 100.0);
    print("forest floor 40-100 m from the eye (the last levels)", mid);
    // A few rows of pixels above the horizon, between the trunks: every pixel of them.
    const Comparison far = compare_with_reference(s, view, setup, on_ground, 100.0, 300.0, 1);
    print("forest floor 100-300 m from the eye (the far field)", far);
    ASSERT_GT(mid.pixels, 300u);
    ASSERT_GT(far.pixels, 1000u);
    EXPECT_LT(far.mean_ref, 0.6) << "the far floor must be in the canopy's shade";
    EXPECT_NEAR(mid.mean, mid.mean_ref, 0.02) << "bias";
    EXPECT_NEAR(far.mean, far.mean_ref, 0.02) << "bias";

    // Without the far field that floor is lit as open sky.
    setup.cascades.far_field_distance = 0.0;
    const Comparison open = compare_with_reference(s, render_view(*ctx, s, setup), setup, on_ground, 100.0, 300.0, 1);
    print("the same without the far field", open);
    EXPECT_GT(open.mean - open.mean_ref, 0.2);
}

// A 15 degree sun from the south throws a crown's shade 11-40 m north: the gaps are 12-35 m
// from the ground along the rays, and the levels' texels are coarsened so that no kernel
// exceeds CascadeOptions::kMaxKernelTexels (level 0: 8.3 mm, not 2.6 mm).
Comparison low_sun_shade(const vk::Context& ctx, const scene::Scene& s, const Camera& camera, const char* what) {
    ViewSetup setup;
    setup.elevation = 15;
    setup.camera = camera;
    const ViewPixels view = render_view(ctx, s, setup);
    const Comparison c = compare_with_reference(s, view, setup, on_ground);
    print(what, c);
    return c;
}

TEST_F(GpuTest, GroundInALowSunsShadeMatchesTheReference) {
    // The garden's maple (trunk at -3, -2), standing 15 m north of it in its shade.
    const Comparison c = low_sun_shade(*ctx, scene::sample_garden(), Camera{{-2, 1.6, -17}, {-3.5, 0, -21}, 60},
                                       "the garden maple's shade, sun 15 degrees");
    ASSERT_GT(c.pixels, 2000u);
    EXPECT_LT(c.mean_ref, 0.6) << "the view must see the crown's shade";
    EXPECT_LT(c.rmse, 0.02); // measured 0.012
    EXPECT_NEAR(c.mean, c.mean_ref, 0.01) << "energy";
}

TEST_F(GpuTest, LoneMapleInALowSunsShade) {
    // The same maple alone at the origin on a 90 m ground plane, looking a few metres deeper
    // into its shade. The ground nearest the camera lies at level 0's southern edge; when the
    // level faded into the next over a band inside its receivers, that band reached ~1.3 m
    // into the ground at 15 degrees (texels stretch 1/sin e along the azimuth) and V there
    // came out 3.4 % too bright (RMSE 0.053). The band now lies outside them
    // (CascadeOptions::kBlendTexels): measured 0.012, no bias.
    scene::Scene s = scene::procedural_tree(scene::tree_preset("maple"), 1);
    s.append(scene::ground_plane(45));
    const Comparison c =
        low_sun_shade(*ctx, s, Camera{{1.5, 1.6, -16}, {-0.5, 0, -21}, 60}, "a lone maple's shade, sun 15 degrees");
    ASSERT_GT(c.pixels, 2000u);
    EXPECT_LT(c.rmse, 0.02);
    EXPECT_NEAR(c.mean, c.mean_ref, 0.01) << "energy";
}

TEST_F(GpuTest, HillsideUnderATreeFindsItsOwnDistance) {
    // A 15 degree slope rising northward from y = 0.05 under the maple's crown.
    scene::Scene s = scene::procedural_tree(scene::tree_preset("maple"), 1);
    scene::Scene hill = scene::ground_plane(4);
    const double slope = 15.0 * M_PI / 180.0;
    for (glm::vec3& p : hill.meshes[0].positions)
        p = glm::vec3(p.x, 0.05 + (4.0 - p.z) * std::tan(slope), p.z - 2.0f);
    for (glm::vec3& n : hill.meshes[0].normals)
        n = glm::vec3(0, std::cos(slope), std::sin(slope));
    s.append(hill);
    ViewSetup setup;
    setup.camera = eye_level_under_maple();
    setup.camera.position.y = 2.2;
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison c =
        compare_with_reference(s, view, setup, [](const glm::dvec3& p) { return p.y > 0.05 && p.z < 1.5; });
    print("15 degree hillside under the maple", c);
    ASSERT_GT(c.pixels, 1000u);
    // Measured 0.0150 (0.029 with one distance for the whole canopy, 0.0193 before the sun map
    // took leaves' coverage of a texel): receivers off the
    // ground give each of level 0's height slabs above them its own distance. The pixels
    // include the trunk, whose side facing away from the sun has V = 0 (RMSE 0.08 over the
    // trunk when that side took its neighbours' light).
    EXPECT_LT(c.rmse, 0.02);
    EXPECT_NEAR(c.mean, c.mean_ref, 0.02) << "energy";
}

TEST_F(GpuTest, TableTopAndBoxSideUnderATree) {
    // A table top 0.76 m high in the shade and a box whose south side faces the sun.
    scene::Scene s = maple_on_ground();
    s.append(scene::box({-0.5, 0.74, -1.5}, {0.6, 0.02, 0.4}, "table_top"));
    s.append(scene::box({1.0, 0.5, -1.0}, {0.3, 0.5, 0.3}, "crate"));
    ViewSetup setup;
    setup.camera = eye_level_under_maple();
    const ViewPixels view = render_view(*ctx, s, setup);
    const Comparison top = compare_with_reference(
        s, view, setup, [](const glm::dvec3& p) { return std::abs(p.y - 0.76) < 2e-3 && p.x < 0.2; });
    print("table top 0.76 m under the maple", top);
    // The side's own pixels: on its plane and 2 mm or more inside its edges. A pixel on the
    // crate's east face within 2 mm of the side's plane is not on the side (that face lies
    // along the sun's rays, n.L = 0, and the reference's rays, started on the edge, hit it).
    const Comparison side = compare_with_reference(s, view, setup, [](const glm::dvec3& p) {
        return std::abs(p.z + 0.7) < 2e-3 && p.x > 0.702 && p.x < 1.298 && p.y > 0.01 && p.y < 0.998;
    });
    print("box side facing the sun", side);
    ASSERT_GT(top.pixels, 100u);
    ASSERT_GT(side.pixels, 50u);
    // Measured 0.018 (0.040 with one distance for the whole canopy, 0.022 before the sun map
    // took leaves' coverage of a texel): 0.76 m nearer the crown the sun images are ~1.3
    // texels of level 0 across. The side 0.015 (0.020 before coverage).
    EXPECT_LT(top.rmse, 0.02);
    EXPECT_LT(side.rmse, 0.02); // 0.079 before taps compared casters with the side's own plane
    EXPECT_NEAR(top.mean, top.mean_ref, 0.02);
    EXPECT_NEAR(side.mean, side.mean_ref, 0.01);
}

TEST_F(GpuTest, PatternHoldsStillAsTheCameraMoves) {
    // The camera moves 1 cm a frame along its own axis for 100 frames, so the centre pixel
    // (odd view size) keeps seeing the same ground point while every cascade window is
    // refitted and re-snapped. Still wind: V there may change only by rounding. The point
    // is one on the edge of a sun spot (V near 1/2), where a shift of the pattern shows most,
    // and stays well inside level 0 (8 m), whose texel is the 33-pixel view's footprint.
    const scene::Scene s = maple_on_ground();
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    ViewSetup setup;
    setup.camera = eye_level_under_maple(); // its field of view; the loop moves it
    setup.width = setup.height = 33;
    setup.cascades.levels = 2;
    setup.cascades.first_distance = 8.0;
    setup.cascades.max_distance = 20.0;
    const glm::dvec3 start = eye_level_under_maple().position;
    glm::dvec3 target(0.0);
    {
        const ViewSetup& survey = setup;
        const ViewPixels view = render_view(renderer, survey);
        double best = 1.0;
        for (size_t i = 0; i < view.v.size(); ++i)
            if (view.surface(i) && on_ground(view.position(i)) && std::abs(view.v[i] - 0.5f) < best) {
                best = std::abs(view.v[i] - 0.5f);
                target = view.position(i);
            }
        ASSERT_LT(best, 0.1) << "the survey must find a spot's edge";
        target.y = 0.0;
    }
    const glm::dvec3 step = 0.01 * glm::normalize(target - start);
    const size_t centre = size_t(setup.height / 2) * setup.width + setup.width / 2;
    double v0 = 0, worst = 0;
    for (int f = 0; f < 100; ++f) {
        setup.camera.position = start + double(f) * step;
        setup.camera.target = target;
        const ViewPixels view = render_view(renderer, setup);
        ASSERT_TRUE(view.surface(centre));
        ASSERT_LT(glm::length(view.position(centre) - target), 2e-3);
        if (f == 0) v0 = view.v[centre];
        worst = std::max(worst, std::abs(view.v[centre] - v0));
    }
    std::printf("[ measured ] V at a fixed ground point (a spot's edge) over 100 frames of 1 cm: %.4f, largest change "
                "%.2g\n",
                v0, worst);
    EXPECT_GT(v0, 0.2);
    EXPECT_LT(v0, 0.8);
    EXPECT_LE(worst, 1e-3);
}

TEST_F(GpuTest, NoSeamAtACascadeBoundary) {
    // The same view with two levels (the boundary at 4 m) and with one fine level reaching
    // past it: near the boundary the two masks agree, so the blend shows no seam.
    const scene::Scene s = maple_on_ground();
    ViewSetup two;
    two.camera = eye_level_under_maple();
    two.cascades.levels = 2;
    two.cascades.first_distance = 4.0;
    two.cascades.max_distance = 12.0;
    ViewSetup one = two;
    one.cascades.levels = 1;
    one.cascades.first_distance = one.cascades.max_distance = 6.0;
    const ViewPixels a = render_view(*ctx, s, two);
    const ViewPixels b = render_view(*ctx, s, one);
    double worst = 0, sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < a.v.size(); ++i) {
        if (!a.surface(i) || !on_ground(a.position(i))) continue;
        const double d = glm::length(a.position(i) - two.camera.position);
        if (d < 3.5 || d > 4.5) continue;
        worst = std::max(worst, double(std::abs(a.v[i] - b.v[i])));
        sum += std::abs(a.v[i] - b.v[i]);
        ++n;
    }
    std::printf("[ measured ] across the level boundary (%zu pixels): mean |dV| %.4f, largest %.4f\n", n,
                sum / double(n), worst);
    ASSERT_GT(n, 200u);
    EXPECT_LT(sum / double(n), 0.02);
}

TEST_F(GpuTest, SameMaskFiveKilometresFromTheOrigin) {
    const glm::dvec3 far(5000.0, 0.0, -5000.0);
    const scene::Scene near_scene = maple_on_ground();
    scene::Scene far_scene = near_scene;
    for (scene::Mesh& m : far_scene.meshes)
        for (glm::vec3& p : m.positions)
            p += glm::vec3(far);
    ViewSetup a;
    a.camera = eye_level_under_maple();
    ViewSetup b = a;
    b.camera.position += far;
    b.camera.target += far;
    b.origin = far;
    const ViewPixels va = render_view(*ctx, near_scene, a);
    const ViewPixels vb = render_view(*ctx, far_scene, b);
    double worst = 0, sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < va.v.size(); ++i) {
        if (va.surface(i) != vb.surface(i)) continue;
        const double d = std::abs(va.v[i] - vb.v[i]);
        worst = std::max(worst, d);
        sum += d;
        ++n;
    }
    std::printf("[ measured ] the maple at the origin and 5 km away: mean |dV| %.2g, largest %.2g\n", sum / double(n),
                worst);
    EXPECT_GT(double(n), 0.99 * double(va.v.size()));
    // The scene's float positions 5 km out are rounded to 0.5 mm, which moves leaf edges:
    // the rare pixels on such an edge differ, the mask as a whole does not.
    EXPECT_LT(sum / double(n), 3e-3);
}
