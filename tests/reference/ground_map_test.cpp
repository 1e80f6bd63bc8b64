// Ground visibility maps: raster convention, sun below the horizon, determinism, threads,
// progress, a MASK cutout pattern, and input validation.
#include "komorebi/base/error.hpp"
#include "komorebi/reference/reference.hpp"
#include "plates.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace {

using kmr::reference::ground_visibility;
using kmr::reference::GroundRect;
using kmr::reference::Options;
using kmr::reference::ReferenceScene;
using kmr::scene::AlphaMode;
using kmr::sun::make_sun_frame;
using kmr::sun::Shape;

Options fast(int samples = 16) {
    Options o;
    o.samples = samples;
    return o;
}

TEST(GroundMap, OpenSkyIsExactlyOne) {
    const auto v =
        ground_visibility(kmr::scene::Scene{}, Shape::disk(), make_sun_frame(20, 75), -1, -1, 1, 1, 8, 8, fast());
    for (float x : v)
        EXPECT_EQ(x, 1.0f);
}

TEST(GroundMap, OpaquePlateAboveIsDark) {
    kmr::scene::Scene s;
    kmr::test::add_quad(s, -50, -50, 50, 50, 3.0, kmr::test::add_material(s, AlphaMode::Opaque));
    for (double e : {90.0, 45.0, 10.0}) {
        const auto v = ground_visibility(s, Shape::disk(), make_sun_frame(e, 30), -1, -1, 1, 1, 8, 8, fast());
        for (float x : v)
            EXPECT_EQ(x, 0.0f) << e;
    }
}

TEST(GroundMap, RasterConventionNorthUp) {
    // An opaque roof over the north-west quadrant (x < 0, z < 0), low enough that the
    // penumbra (0.1 m * tan(alpha) = 0.5 mm) stays inside the pixels next to the edges.
    kmr::scene::Scene s;
    kmr::test::add_quad(s, -5, -5, 0, 0, 0.1, kmr::test::add_material(s, AlphaMode::Opaque));
    const GroundRect rect{-1, -1, 1, 1, 8, 4};
    const auto v = ground_visibility(ReferenceScene(s), Shape::disk(), make_sun_frame(90, 0), rect, fast());
    for (int j = 0; j < rect.height; ++j)
        for (int i = 0; i < rect.width; ++i) {
            const glm::dvec3 c = rect.pixel_centre(i, j);
            // Pixel centre x = x0 + (i + 1/2) (x1 - x0) / W, z likewise; row 0 = north.
            EXPECT_DOUBLE_EQ(c.x, -1 + (i + 0.5) * 2.0 / 8);
            EXPECT_DOUBLE_EQ(c.z, -1 + (j + 0.5) * 2.0 / 4);
            const bool shadowed = i < 4 && j < 2;
            EXPECT_EQ(v[j * rect.width + i], shadowed ? 0.0f : 1.0f) << i << "," << j;
        }
}

TEST(GroundMap, MaskCutoutPattern) {
    // A 4x4 checker alpha texture on a 1 m quad at 5 cm: the ground shows the checker.
    kmr::scene::Scene s;
    kmr::scene::Texture t;
    t.width = t.height = 4;
    t.rgba.assign(64, 255);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            t.rgba[(y * 4 + x) * 4 + 3] = (x + y) % 2 ? 255 : 0;
    s.textures.push_back(t);
    kmr::test::add_quad(s, 0, 0, 1, 1, 0.05, kmr::test::add_material(s, AlphaMode::Mask, 1.0f, 0));
    const auto v = ground_visibility(s, Shape::disk(), make_sun_frame(90, 0), 0, 0, 1, 1, 16, 16, fast());
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            const bool opaque = (i / 4 + j / 4) % 2 == 1;
            EXPECT_EQ(v[j * 16 + i], opaque ? 0.0f : 1.0f) << i << "," << j;
        }
}

TEST(GroundMap, SunBelowHorizonIsDark) {
    for (double e : {0.0, -10.0}) {
        const auto v =
            ground_visibility(kmr::scene::Scene{}, Shape::disk(), make_sun_frame(e, 90), -1, -1, 1, 1, 4, 4, fast());
        for (float x : v)
            EXPECT_EQ(x, 0.0f);
    }
    // Sun centred on the horizon with a tiny elevation: the lower half is below ground.
    const double e = 0.05; // degrees, well inside the 0.2666 degree radius
    const auto v =
        ground_visibility(kmr::scene::Scene{}, Shape::disk(), make_sun_frame(e, 90), -1, -1, 1, 1, 2, 2, fast(4096));
    // Directions with du <= -tan(e) point into the ground: the disk above that chord.
    const double c = std::tan(e * M_PI / 180) / std::tan(0.2666 * M_PI / 180);
    const double visible = 1.0 - (std::acos(c) - c * std::sqrt(1 - c * c)) / M_PI;
    for (float x : v)
        EXPECT_NEAR(x, visible, 0.01);
}

TEST(GroundMap, FullEclipseIsDark) {
    kmr::sun::ShapeDesc d;
    d.kind = kmr::sun::ShapeKind::Eclipse;
    d.moon_radius_deg = 0.28;
    const auto v =
        ground_visibility(kmr::scene::Scene{}, Shape::create(d), make_sun_frame(50, 90), -1, -1, 1, 1, 4, 4, fast());
    for (float x : v)
        EXPECT_EQ(x, 0.0f);
}

TEST(GroundMap, DeterministicWhateverTheThreads) {
    const kmr::scene::Scene s = kmr::test::pinhole_plate(1.0, 0.004);
    const ReferenceScene rs(s);
    const GroundRect rect{-0.02, -0.02, 0.02, 0.02, 24, 24};
    Options one = fast(64);
    one.threads = 1;
    Options two = fast(64);
    two.threads = 2;
    const auto a = ground_visibility(rs, Shape::disk(), make_sun_frame(90, 0), rect, one);
    const auto b = ground_visibility(rs, Shape::disk(), make_sun_frame(90, 0), rect, two);
    EXPECT_EQ(a, b);
    two.seed = 99;
    EXPECT_NE(a, ground_visibility(rs, Shape::disk(), make_sun_frame(90, 0), rect, two));
}

TEST(GroundMap, ProgressReachesOne) {
    std::vector<double> seen;
    Options o = fast();
    o.threads = 2;
    o.progress = [&](double f) { seen.push_back(f); };
    ground_visibility(kmr::scene::Scene{}, Shape::disk(), make_sun_frame(60, 0), -1, -1, 1, 1, 4, 10, o);
    ASSERT_EQ(seen.size(), 10u);
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    for (size_t i = 1; i < seen.size(); ++i)
        EXPECT_GT(seen[i], seen[i - 1]);
}

TEST(GroundMap, RejectsBadInput) {
    const kmr::scene::Scene s;
    const auto f = make_sun_frame(45, 0);
    auto message = [&](auto call) {
        try {
            call();
        } catch (const kmr::InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_NE(message([&] { ground_visibility(s, Shape::disk(), f, 1, -1, 1, 1, 4, 4); }).find("x0 < x1"),
              std::string::npos);
    EXPECT_NE(message([&] { ground_visibility(s, Shape::disk(), f, -1, 1, 1, -1, 4, 4); }).find("z0 < z1"),
              std::string::npos);
    EXPECT_NE(message([&] { ground_visibility(s, Shape::disk(), f, -1, -1, 1, 1, 0, 4); }).find("width"),
              std::string::npos);
    EXPECT_NE(message([&] { ground_visibility(s, Shape::disk(), f, -1, -1, 1, 1, 4, 4, fast(0)); }).find("samples"),
              std::string::npos);
}

} // namespace
