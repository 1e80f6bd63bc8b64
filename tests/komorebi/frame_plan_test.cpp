// The frame plan without a device: what a view's frame computes, skips and reuses is decided
// on the CPU from the settings, the camera, the sun's shape and the casters' bounds.
#include "komorebi/base/error.hpp"
#include "plan/frame_plan.hpp"
#include "plan/wind_motion.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace {

using namespace kmr;

/// A crown of 1 m boxes, 3-9 m up over 20 m x 20 m around the origin, one mesh each; the wind
/// moves them.
SceneSummary grove() {
    SceneSummary s;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) {
            SceneSummary::Mesh m;
            m.bounds.extend(glm::vec3(4.0f * i - 0.5f, 3.0f, 4.0f * j - 0.5f));
            m.bounds.extend(glm::vec3(4.0f * i + 0.5f, 9.0f, 4.0f * j + 0.5f));
            m.moves = true;
            s.casters.extend(m.bounds.min);
            s.casters.extend(m.bounds.max);
            s.meshes.push_back(m);
        }
    return s;
}

ViewPlanInput eye_level() {
    ViewPlanInput v;
    v.camera = {{0.0, 1.6, 6.0}, {0.0, 1.0, 0.0}, 50.0};
    v.width = 1280;
    v.height = 720;
    return v;
}

/// eye_level() with every level following the wind each frame (CascadeOptions::wind_refresh
/// all 1): the motion bound alone decides what wind frames keep.
ViewPlanInput eye_level_every_frame() {
    ViewPlanInput v = eye_level();
    v.cascades.wind_refresh = {1, 1, 1, 1};
    return v;
}

DappledSettings still() {
    DappledSettings s;
    s.wind = make_wind_gpu(WindSettings{0.0}, 0.0);
    return s;
}

const sun::Shape kSun = sun::Shape::disk();

TEST(FramePlan, SunBelowTheHorizonPlansNoLevel) {
    DappledSettings s = still();
    s.sun_elevation_deg = -5.0;
    const FramePlan plan = plan_view(s, eye_level(), kSun, grove());
    EXPECT_FALSE(plan.sun.up);
    EXPECT_TRUE(plan.levels.empty());
    const LevelPlan map = plan_sun_map(s, kSun, grove());
    EXPECT_FALSE(map.frame.active);
    EXPECT_NE(map.frame.skipped.find("horizon"), std::string::npos) << map.frame.skipped;
}

TEST(FramePlan, LevelsGrowCoarserOutwardAndOnlyTheFinestRunsLayered) {
    const FramePlan plan = plan_view(still(), eye_level(), kSun, grove());
    ASSERT_EQ(plan.levels.size(), 4u);
    ASSERT_EQ(plan.cascades.size(), 4u);
    EXPECT_TRUE(plan.sun.up);
    for (size_t k = 0; k < plan.levels.size(); ++k) {
        const LevelPlan& l = plan.levels[k];
        SCOPED_TRACE(k);
        EXPECT_TRUE(l.frame.active);
        EXPECT_FALSE(l.reused);
        EXPECT_TRUE(l.keep); // still wind: every computed level is kept for later frames
        EXPECT_EQ(l.settings.receivers, plan.cascades[k].receivers);
        if (k > 0) {
            EXPECT_GT(l.frame.ls.texel, plan.levels[k - 1].frame.ls.texel);
            EXPECT_NE(l.frame.method, KernelMethod::Layered);
        }
        EXPECT_FALSE(l.draws.empty());
    }
    EXPECT_EQ(plan.levels[0].frame.method, KernelMethod::Layered);
    EXPECT_FALSE(plan.mark_tiles); // kept levels compute their whole map
}

TEST(FramePlan, EachLevelNamesHowItsReceiversOffTheGroundAreEvaluated) {
    // Casters 3-9 m up: their ground kernels differ by many texels, so level 0 needs layers.
    for (KernelMethod m : {KernelMethod::Sat, KernelMethod::Separable, KernelMethod::Brute, KernelMethod::Auto}) {
        DappledSettings s = still();
        s.method = m;
        const FramePlan plan = plan_view(s, eye_level(), kSun, grove());
        ASSERT_EQ(plan.levels.size(), 4u);
        const OffGroundKernel& finest = plan.levels[0].frame.off_ground;
        EXPECT_TRUE(finest.height_slabs) << kernel_method_name(m) << ": " << finest.name;
        EXPECT_EQ(finest.name, "height slabs (4)");
        for (size_t k = 1; k < plan.levels.size(); ++k) { // only level 0's slabs are bound
            const OffGroundKernel& coarse = plan.levels[k].frame.off_ground;
            EXPECT_FALSE(coarse.height_slabs) << kernel_method_name(m) << " level " << k;
            EXPECT_EQ(coarse.name.rfind("blocker search, 16 + 64 taps", 0), 0u) << coarse.name;
            EXPECT_EQ(coarse.search_taps, 16);
            EXPECT_EQ(coarse.kernel_taps, 64);
        }
    }
    DappledSettings s = still();
    s.method = KernelMethod::Hard;
    for (const LevelPlan& level : plan_view(s, eye_level(), kSun, grove()).levels) {
        EXPECT_EQ(level.frame.off_ground.kernel_taps, 0);
        EXPECT_FALSE(level.frame.off_ground.height_slabs);
        EXPECT_EQ(level.frame.off_ground.name, "hard at its own height");
    }
    s.method = KernelMethod::Pcss;
    s.pcss.blocker_taps = 8;
    s.pcss.pcf_taps = 48;
    for (const LevelPlan& level : plan_view(s, eye_level(), kSun, grove()).levels) {
        EXPECT_EQ(level.frame.off_ground.search_taps, 8);
        EXPECT_EQ(level.frame.off_ground.kernel_taps, 48);
        EXPECT_EQ(level.frame.off_ground.name, "pcss at its own height, 8 + 48 taps");
    }
    // A ground map has no receivers off the ground: it never draws slabs for them.
    s.method = KernelMethod::Sat;
    EXPECT_FALSE(plan_sun_map(s, kSun, grove()).frame.off_ground.height_slabs);
}

TEST(FramePlan, AStillViewReusesEveryLevelAndWindReusesNone) {
    const FramePlan first = plan_view(still(), eye_level(), kSun, grove());
    const FramePlan second = plan_view(still(), eye_level(), kSun, grove(), &first);
    EXPECT_EQ(second.levels_reused(), 4u);
    // and the third still frame too: a reused level stays kept
    EXPECT_EQ(plan_view(still(), eye_level(), kSun, grove(), &second).levels_reused(), 4u);

    DappledSettings windy = still();
    windy.wind = make_wind_gpu(WindSettings{}, 1.0);
    const FramePlan moving = plan_view(windy, eye_level_every_frame(), kSun, grove(), &first);
    EXPECT_EQ(moving.levels_reused(), 0u);
    for (const LevelPlan& l : moving.levels)
        EXPECT_FALSE(l.keep);
    EXPECT_TRUE(moving.mark_tiles);       // levels not kept compute the tiles the view reads
    EXPECT_TRUE(moving.levels[0].marked); // layered reads the marks
    // Wind stopped again: nothing was kept while it blew.
    EXPECT_EQ(plan_view(still(), eye_level(), kSun, grove(), &moving).levels_reused(), 0u);
}

TEST(FramePlan, WithWindTheCoarseLevelsAreKeptWhileTheirLeavesMoveLessThanTheThreshold) {
    // Frames 1/60 s apart: the wind moves a twig tip wind_speed_bound / 60 m a frame.
    DappledSettings windy = still();
    const WindSettings wind;
    windy.wind = make_wind_gpu(wind, 10.0);
    const double per_frame = wind_speed_bound(windy.wind) / 60.0;
    EXPECT_GT(per_frame, 0.01);
    EXPECT_LT(per_frame, 0.05);
    ViewPlanInput view = eye_level_every_frame();
    view.cascades.cache_motion_texels = 0.25; // the default, 0, keeps nothing the wind moves
    const double threshold = view.cascades.cache_motion_texels;
    FramePlan plan = plan_view(windy, view, kSun, grove());
    std::vector<FramePlan> plans;
    for (int f = 1; f <= 8; ++f) {
        windy.wind = make_wind_gpu(wind, 10.0 + f / 60.0);
        plan = plan_view(windy, view, kSun, grove(), &plan);
        plans.push_back(plan);
    }
    const size_t last = plan.levels.size() - 1;
    ASSERT_EQ(last, 3u);
    const double texel0 = plan.levels[0].frame.ls.texel;
    const double texel3 = plans[0].levels[last].frame.ls.texel;
    ASSERT_LT(per_frame, threshold * texel3) << "the coarsest level must be keepable";
    ASSERT_GT(per_frame, threshold * texel0) << "level 0 must not be";
    // Level 0 is computed every frame; the coarsest is computed, then taken for as many
    // frames as its threshold allows, then computed again.
    const int span = int(std::floor(threshold * texel3 / per_frame)); // frames a kept level lasts
    int reused3 = 0;
    for (const FramePlan& p : plans) {
        EXPECT_FALSE(p.levels[0].reused || p.levels[0].keep);
        EXPECT_TRUE(p.levels[0].marked);
        reused3 += p.levels[last].reused ? 1 : 0;
        if (p.levels[last].keep) EXPECT_FALSE(p.levels[last].marked); // a kept level computes its whole map
    }
    EXPECT_GE(reused3, 8 * span / (span + 1) - 1);
    EXPECT_LE(reused3, 8 * span / (span + 1) + 1);
    // A wind that changes (stronger) invalidates what was kept.
    DappledSettings stronger = windy;
    stronger.wind = make_wind_gpu(WindSettings{2.0}, 10.0 + 9 / 60.0);
    EXPECT_EQ(plan_view(stronger, view, kSun, grove(), &plan).levels_reused(), 0u);
    // With the default threshold (0) nothing is kept while the wind blows; a wind whose time
    // holds (a paused game) moves nothing, and every level is kept and taken.
    windy.wind = make_wind_gpu(wind, 10.0 + 9 / 60.0);
    const FramePlan blowing = plan_view(windy, eye_level_every_frame(), kSun, grove(), &plans[6]);
    for (const LevelPlan& l : blowing.levels)
        EXPECT_FALSE(l.keep);
    const FramePlan held = plan_view(windy, eye_level_every_frame(), kSun, grove(), &blowing);
    for (const LevelPlan& l : held.levels)
        EXPECT_TRUE(l.keep);
    EXPECT_EQ(plan_view(windy, eye_level_every_frame(), kSun, grove(), &held).levels_reused(), 4u);
}

TEST(FramePlan, WithWindTheFarLevelsAreComputedOnAlternateFramesStaggered) {
    // The default wind_refresh (1, 1, 2, 2): levels 0 and 1 every frame; levels 2 and 3 every
    // second frame, never on the same frame, standing in between; casters at rest past
    // still_casters_from are kept as still levels.
    const CascadeOptions defaults;
    ASSERT_EQ(defaults.wind_refresh, (std::array<uint32_t, kMaxLevels>{1, 1, 2, 2}));
    DappledSettings windy = still();
    const WindSettings wind;
    windy.wind = make_wind_gpu(wind, 10.0);
    FramePlan plan = plan_view(windy, eye_level(), kSun, grove());
    ASSERT_EQ(plan.levels.size(), 4u);
    int computed[4] = {0, 0, 0, 0};
    for (int f = 1; f <= 8; ++f) {
        windy.wind = make_wind_gpu(wind, 10.0 + f / 60.0);
        plan = plan_view(windy, eye_level(), kSun, grove(), &plan);
        for (size_t k = 0; k < 4; ++k) {
            computed[k] += plan.levels[k].reused ? 0 : 1;
            EXPECT_EQ(plan.levels[k].wind_update, k < 2 ? WindUpdate::EveryFrame : WindUpdate::EveryKFrames);
        }
        EXPECT_NE(plan.levels[2].reused, plan.levels[3].reused) << "frame " << f << ": the far levels alternate";
        EXPECT_FALSE(plan.levels[0].keep) << "level 0 follows the wind: nothing to keep";
    }
    EXPECT_EQ(computed[0], 8);
    EXPECT_EQ(computed[1], 8);
    EXPECT_EQ(computed[2], 4);
    EXPECT_EQ(computed[3], 4);

    ViewPlanInput rest = eye_level();
    rest.cascades.still_casters_from = 2;
    windy.wind = make_wind_gpu(wind, 10.0);
    plan = plan_view(windy, rest, kSun, grove());
    for (int f = 1; f <= 3; ++f) {
        windy.wind = make_wind_gpu(wind, 10.0 + f / 60.0);
        plan = plan_view(windy, rest, kSun, grove(), &plan);
        EXPECT_EQ(plan.levels[2].wind_update, WindUpdate::StillCasters);
        EXPECT_TRUE(plan.levels[2].reused && plan.levels[3].reused) << "frame " << f << ": casters at rest hold still";
        EXPECT_TRUE(plan.levels[2].settings.wind.still());
    }
}

TEST(FramePlan, LevelsTheCameraWalksOutOfAreComputedAgain) {
    const FramePlan first = plan_view(still(), eye_level(), kSun, grove());
    ViewPlanInput step = eye_level();
    step.camera.position.x += 0.01; // windows snap to 32 texels: a centimetre keeps them
    step.camera.target.x += 0.01;
    EXPECT_EQ(plan_view(still(), step, kSun, grove(), &first).levels_reused(), 4u);
    ViewPlanInput walk = eye_level();
    walk.camera.position.x += 30.0;
    walk.camera.target.x += 30.0;
    const FramePlan walked = plan_view(still(), walk, kSun, grove(), &first);
    EXPECT_LT(walked.levels_reused(), 4u);
    EXPECT_FALSE(walked.levels[0].reused);
}

TEST(FramePlan, ASunThatMovedOrSettingsThatChangedReuseNothing) {
    const FramePlan first = plan_view(still(), eye_level(), kSun, grove());
    DappledSettings later = still();
    later.sun_elevation_deg += 0.01;
    EXPECT_EQ(plan_view(later, eye_level(), kSun, grove(), &first).levels_reused(), 0u);
    DappledSettings sat = still();
    sat.method = KernelMethod::Sat;
    EXPECT_EQ(plan_view(sat, eye_level(), kSun, grove(), &first).levels_reused(), 0u);
    ViewPlanInput no_store = eye_level();
    no_store.can_keep = false; // a caller that keeps no images reuses none
    const FramePlan plain = plan_view(still(), no_store, kSun, grove(), &first);
    EXPECT_EQ(plain.levels_reused(), 0u);
    for (const LevelPlan& l : plain.levels)
        EXPECT_FALSE(l.keep);
}

TEST(FramePlan, CastersOutsideTheLightVolumeAreCulled) {
    DappledSettings s = still();
    s.receivers = {40.0, 40.0, 43.0, 43.0}; // 30 m south-east of the grove: a 60 degree sun's rays miss it
    const LevelPlan far = plan_sun_map(s, kSun, grove());
    EXPECT_TRUE(far.frame.sun.up);
    EXPECT_FALSE(far.frame.active);
    EXPECT_EQ(far.frame.uniform_visibility, 1.0f);
    EXPECT_EQ(far.frame.casters_culled, 25u);
    s.receivers = {-1.0, 1.0, 1.0, 5.0}; // under the crown, north of its centre
    const LevelPlan near = plan_sun_map(s, kSun, grove());
    EXPECT_TRUE(near.frame.active);
    EXPECT_EQ(near.frame.casters_drawn + near.frame.casters_culled, 25u);
    EXPECT_GT(near.frame.casters_culled, 0u);
    s.skip_unneeded = false; // every caster, culled or not
    EXPECT_EQ(plan_sun_map(s, kSun, grove()).draws.instances, 25u);
}

} // namespace

/// `grove` and, 150-250 m ahead of the eye (north: the camera looks toward -z), a wood of
/// 10 m crowns 20 m apart: ground past the last level (100 m) in its shade.
SceneSummary grove_and_far_wood() {
    SceneSummary s = grove();
    SceneSummary::Mesh wood;
    wood.casts = true;
    for (int i = -5; i <= 5; ++i)
        for (int j = 0; j <= 5; ++j) {
            scene::Bounds b;
            b.extend(glm::vec3(20.0f * i - 5.0f, 4.0f, -150.0f - 20.0f * j - 5.0f));
            b.extend(glm::vec3(20.0f * i + 5.0f, 14.0f, -150.0f - 20.0f * j + 5.0f));
            wood.instances.push_back(b);
            wood.bounds.extend(b);
        }
    wood.first_instance = uint32_t(s.meshes.size());
    s.casters.extend(wood.bounds);
    s.meshes.push_back(wood);
    return s;
}

TEST(FramePlan, TheFarFieldShadesGroundPastTheLastLevelAndIsKept) {
    // The grove alone shades nothing past the last level: no far field.
    const FramePlan near_only = plan_view(still(), eye_level(), kSun, grove());
    EXPECT_FALSE(near_only.far.needed);

    // A wood 150 m ahead: the far field's map, hard (V = T), every crown at its coarsest
    // detail, its window around the eye to the reach.
    const SceneSummary scene = grove_and_far_wood();
    DappledSettings wind = still();
    wind.wind = make_wind_gpu(WindSettings{1.0}, 0.0);
    const FramePlan first = plan_view(wind, eye_level(), kSun, scene);
    ASSERT_TRUE(first.far.needed);
    EXPECT_FALSE(first.far.reused);
    EXPECT_TRUE(first.far.map.frame.active);
    EXPECT_EQ(first.far.map.run, KernelMethod::Hard);
    EXPECT_EQ(first.far.map.draws.instances, 25u + 66u);
    const GroundRect window = first.far.map.settings.receivers;
    const double reach = CascadeOptions{}.far_field_distance;
    EXPECT_LE(window.x0, -reach);
    EXPECT_LE(window.z0, 6.0 - reach);
    EXPECT_GE(window.x1, reach);
    EXPECT_GE(window.z1, 6.0 + reach);

    // The next frame, the wind moved on and the camera walked 20 m: the kept far field stands.
    wind.wind = make_wind_gpu(WindSettings{1.0}, 0.5);
    ViewPlanInput walked = eye_level();
    walked.camera.position.z -= 20.0, walked.camera.target.z -= 20.0;
    const FramePlan second = plan_view(wind, walked, kSun, scene, &first);
    ASSERT_TRUE(second.far.needed);
    EXPECT_TRUE(second.far.reused);

    // The sun moved, or the camera walked past its snapping step: computed again.
    DappledSettings moved = wind;
    moved.sun_azimuth_deg += 1.0;
    EXPECT_FALSE(plan_view(moved, walked, kSun, scene, &second).far.reused);
    walked.camera.position.z -= 80.0, walked.camera.target.z -= 80.0;
    const FramePlan away = plan_view(wind, walked, kSun, scene, &second);
    EXPECT_TRUE(away.far.needed);
    EXPECT_FALSE(away.far.reused);

    // Turned off: no far field (V = 1 past the last level).
    ViewPlanInput off = eye_level();
    off.cascades.far_field_distance = 0.0;
    EXPECT_FALSE(plan_view(wind, off, kSun, scene).far.needed);
    off.cascades.far_field_distance = -1.0;
    EXPECT_THROW(plan_view(wind, off, kSun, scene), InputError);
}

TEST(FramePlan, AWindPolicyOutOfRangeIsRefusedByName) {
    ViewPlanInput view = eye_level();
    view.cascades.wind_refresh = {1, 0, 2, 2};
    try {
        plan_view(still(), view, kSun, grove());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("wind_refresh must lie in [1, 60] frames, got 0"), std::string::npos)
            << e.what();
    }
    view = eye_level();
    view.cascades.still_casters_from = 5;
    EXPECT_THROW(plan_view(still(), view, kSun, grove()), InputError);
}

TEST(FramePlan, CastersThatCannotMoveAreStillWhateverTheWindSays) {
    // A scene without wind data (a host's glTF tree as it comes): a blowing wind moves nothing,
    // so the levels are kept and taken as under a still wind, and the plan carries a still wind.
    SceneSummary rigid = grove();
    for (SceneSummary::Mesh& m : rigid.meshes)
        m.moves = false;
    DappledSettings windy = still();
    windy.wind = make_wind_gpu(WindSettings{}, 1.0);
    const FramePlan first = plan_view(windy, eye_level_every_frame(), kSun, rigid);
    EXPECT_TRUE(first.wind.still());
    windy.wind = make_wind_gpu(WindSettings{}, 2.0);
    const FramePlan second = plan_view(windy, eye_level_every_frame(), kSun, rigid, &first);
    EXPECT_EQ(second.levels_reused(), 4u);
    // The same casters with wind data move: nothing is taken.
    const FramePlan moving = plan_view(windy, eye_level_every_frame(), kSun, grove(), &first);
    EXPECT_FALSE(moving.wind.still());
    EXPECT_EQ(moving.levels_reused(), 0u);
}
