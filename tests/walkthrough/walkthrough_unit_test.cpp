// The walkthrough's parts that need no device: command line, camera paths and the fly
// camera, the eclipse geometry, frame statistics, the contact sheet layout.

#include "animation.hpp"
#include "camera_controller.hpp"
#include "camera_path.hpp"
#include "contact_sheet.hpp"
#include "frame_stats.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "options.hpp"
#include "sun_setup.hpp"
#include "walk_settings.hpp"

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace kmr::walkthrough {
namespace {

Options parse(std::vector<std::string> args) {
    args.insert(args.begin(), "komorebi-walkthrough");
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    return parse_options(int(argv.size()), argv.data());
}

std::string error_of(std::vector<std::string> args) {
    try {
        parse(std::move(args));
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(WalkthroughOptions, DefaultsAndFlags) {
    const Options d = parse({});
    EXPECT_EQ(d.frames, 0u);
    EXPECT_EQ(d.width, 1280u);
    EXPECT_EQ(d.camera_path, "fixed");
    EXPECT_EQ(parse({"--headless"}).frames, 120u);
    const Options o = parse({"--frames", "7", "--size", "320x200", "--wind", "0", "--camera-path", "orbit",
                             "--headless", "--out", "x", "--resize-at", "3:300x100", "--method", "brute"});
    EXPECT_EQ(o.frames, 7u);
    EXPECT_EQ(o.width, 320u);
    EXPECT_EQ(o.height, 200u);
    EXPECT_EQ(o.wind, 0.0);
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.resize_frame, 3u);
    EXPECT_EQ(o.resize_width, 300u);
    EXPECT_EQ(o.method, KernelMethod::Brute);
}

TEST(WalkthroughOptions, BadValuesNameTheOption) {
    EXPECT_NE(error_of({"--camera-path", "loop"}).find("fixed, orbit, walk"), std::string::npos);
    EXPECT_NE(error_of({"--frames", "0"}).find("--frames"), std::string::npos);
    EXPECT_NE(error_of({"--size", "10x"}).find("--size"), std::string::npos);
    EXPECT_NE(error_of({"--wind", "-1"}).find("--wind"), std::string::npos);
    EXPECT_NE(error_of({"--date", "2024-02-30"}).find("day"), std::string::npos);
    EXPECT_NE(error_of({"--time", "25:00"}).find("hour"), std::string::npos);
    EXPECT_NE(error_of({"--sun-elevation", "30"}).find("together"), std::string::npos);
    EXPECT_NE(error_of({"--sun-shape", "moon"}).find("--sun-shape"), std::string::npos);
    EXPECT_NE(error_of({"--method", "fastest"}).find("fastest"), std::string::npos);
    EXPECT_NE(error_of({"--no-such-flag"}).find("no-such-flag"), std::string::npos);
    EXPECT_NE(error_of({"--headless", "--animation", "no/such/dir/a.gif"}).find("does not exist"), std::string::npos);
    EXPECT_NE(error_of({"--headless", "--animation", "a.webp"}).find(".gif"), std::string::npos);
    EXPECT_NE(error_of({"--animation", "a.gif"}).find("--headless"), std::string::npos);
    EXPECT_NE(error_of({"--headless", "--animation-fps", "0"}).find("--animation-fps"), std::string::npos);
}

// The animated GIF holds every frame, in order, at the asked rate, looping forever.
TEST(WalkthroughAnimation, WritesEveryFrameAsALoopingGif) {
    const uint32_t w = 8, h = 4;
    Animation a(w, h, 20);
    for (uint8_t f = 0; f < 3; ++f)
        a.add(std::vector<uint8_t>(w * h * 4, uint8_t(40 + 80 * f)));
    const std::string path = ::testing::TempDir() + "walkthrough_animation_test.gif";
    a.write(path);
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    int subimages = 0;
    std::vector<int> grey;
    while (in->seek_subimage(subimages, 0)) {
        const OIIO::ImageSpec& spec = in->spec();
        EXPECT_EQ(spec.width, int(w));
        std::vector<uint8_t> px(size_t(spec.width) * spec.height * spec.nchannels);
        ASSERT_TRUE(in->read_image(subimages, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data()));
        grey.push_back(px[0]);
        if (subimages == 0) {
            const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
            ASSERT_NE(fps, nullptr);
            const int* r = static_cast<const int*>(fps->data());
            EXPECT_NEAR(double(r[0]) / r[1], 20.0, 1e-9);
            EXPECT_EQ(spec.get_int_attribute("oiio:LoopCount", -1), 0);
        }
        ++subimages;
    }
    EXPECT_EQ(subimages, 3);
    ASSERT_EQ(grey.size(), 3u);
    for (int f = 0; f < 3; ++f)
        EXPECT_NEAR(grey[size_t(f)], 40 + 80 * f, 2) << "frame " << f;
}

TEST(WalkthroughSun, DefaultIsTenInTheMorningInKyoto) {
    const WalkSettings s = settings_from(parse({}));
    EXPECT_NEAR(s.sun.elevation_deg, 61.8, 0.2); // 21 June 2024 10:00 JST
    EXPECT_NEAR(s.sun.azimuth_deg, 106.1, 0.3);  // east-south-east
    const WalkSettings fixed = settings_from(parse({"--sun-elevation", "20", "--sun-azimuth", "200"}));
    EXPECT_FALSE(fixed.sun.use_clock);
    EXPECT_EQ(fixed.sun.elevation_deg, 20.0);
}

TEST(WalkthroughSun, EclipseOffsetHidesTheAskedShare) {
    // Two unit disks d apart overlap by the lens area; 0 apart hide everything, 2 apart nothing.
    EXPECT_NEAR(overlap_distance(1.0, 1.0), 0.0, 1e-9);
    EXPECT_NEAR(overlap_distance(0.0, 1.0), 2.0, 1e-9);
    const double d = overlap_distance(0.5, 1.0);
    const double x = d / 2.0;
    EXPECT_NEAR((2.0 * std::acos(x) - 2.0 * x * std::sqrt(1.0 - x * x)) / M_PI, 0.5, 1e-9);
    SunSettings s;
    s.shape = SunShapeChoice::Eclipse;
    s.eclipse_percent = 60.0;
    const sun::Shape shape = sun::Shape::create(shape_desc(s, assets_dir()));
    EXPECT_NEAR(shape.visible_fraction(), 0.4, 0.01);
    s.shape = SunShapeChoice::Star;
    EXPECT_EQ(sun::Shape::create(shape_desc(s, assets_dir())).kind(), sun::ShapeKind::Image);
}

TEST(WalkthroughCamera, PathsAreDeterministicAndFixedHoldsStill) {
    samples::CanopyView view;
    view.tree = {-3, 0, -2};
    view.focus = {-6, 0, -3};
    view.away = glm::normalize(view.focus - view.tree);
    for (const char* name : {"fixed", "orbit", "walk"}) {
        const CameraPath path = find_camera_path(name);
        ASSERT_NE(path, nullptr) << name;
        const Camera a = path(view, 3.25), b = path(view, 3.25);
        EXPECT_EQ(a.position, b.position) << name;
        EXPECT_GT(a.position.y, 1.0) << name;
    }
    EXPECT_EQ(find_camera_path("fixed")(view, 0.0).position, find_camera_path("fixed")(view, 99.0).position);
    EXPECT_NE(find_camera_path("orbit")(view, 0.0).position, find_camera_path("orbit")(view, 5.0).position);
    EXPECT_EQ(find_camera_path("nope"), nullptr);
    // The default close-up stands near the spots, not above the canopy.
    const Camera c = samples::close_up_camera(view);
    EXPECT_LT(glm::length(c.position - view.focus), 4.5);
    EXPECT_NEAR(c.position.y, 1.6, 1e-9) << "eye level";
    EXPECT_LT(c.target.y, c.position.y) << "looking down at the spots";
}

TEST(WalkthroughCamera, CanopyViewFindsTheSpots) {
    scene::Scene garden = scene::ground_plane(10.0f);
    garden.append(scene::procedural_tree(scene::tree_preset("maple"), 1u, {2.0f, 0.0f, 1.0f}));
    const samples::CanopyView v = samples::canopy_view(garden, sun::make_sun_frame(45.0, 180.0));
    EXPECT_NEAR(v.tree.x, 2.0, 0.5);
    EXPECT_NEAR(v.tree.z, 1.0, 0.5);
    EXPECT_LT(v.focus.z, v.tree.z - 2.0); // a southern sun throws the spots north (-Z)
    EXPECT_NEAR(v.focus.x, v.tree.x, 1e-6);
}

TEST(WalkthroughCamera, FlyCameraMovesAndTurns) {
    Camera start;
    start.position = {0, 1.7, 0};
    start.target = {0, 1.7, -1}; // looking north
    FlyCamera fly(start);
    FlyInput in;
    in.forward = true;
    fly.update(in, 1.0);
    EXPECT_NEAR(fly.camera().position.z, -1.5, 1e-9); // 1.5 m/s north
    EXPECT_TRUE(fly.moved());
    in = {};
    in.mouse_dx = 600.0; // 90 degrees to the right: east
    fly.update(in, 0.1);
    const glm::dvec3 d = fly.camera().target - fly.camera().position;
    EXPECT_NEAR(d.x, 1.0, 1e-9);
    in = {};
    in.down = true;
    fly.update(in, 10.0);
    EXPECT_GE(fly.camera().position.y, 0.05);
    fly.update({}, 0.1);
    EXPECT_FALSE(fly.moved());
}

TEST(WalkthroughStats, MediansOverTheWindowPerPassGroup) {
    FrameStats stats(3);
    for (int f = 1; f <= 5; ++f) {
        graph::FrameTimings t;
        t.frame = uint64_t(f);
        t.passes = {{"sun", 10.0 * f}, {"kernel.sat_rows", 1.0}, {"kernel.sat", 2.0}};
        stats.add(t, 100.0 * f);
        stats.add(t, 100.0 * f); // the same timings again are not counted twice
    }
    const auto medians = stats.pass_medians();
    ASSERT_EQ(medians.size(), 2u);
    EXPECT_EQ(medians[0].first, "kernel");
    EXPECT_DOUBLE_EQ(medians[0].second, 3.0);
    EXPECT_DOUBLE_EQ(medians[1].second, 40.0); // frames 3, 4, 5
    EXPECT_EQ(stats.profile().frames(), 5u);
    EXPECT_EQ(stats.gpu_history().size(), 3u);
}

TEST(WalkthroughContactSheet, TilesEvenlySpacedFrames) {
    ContactSheet sheet(64, 32, 10, 4, 2, 4);
    EXPECT_EQ(sheet.sheet_width(), 32u);
    EXPECT_EQ(sheet.sheet_height(), 16u);
    ContactSheet few(64, 32, 2, 16, 4, 4); // fewer frames than tiles
    EXPECT_EQ(few.sheet_width(), 32u);
    EXPECT_EQ(few.sheet_height(), 8u);
}

} // namespace
} // namespace kmr::walkthrough
