// Through a pinhole the sun's image lands point-reflected: the point of the sun at
// observer offset (dr, du) lands at g - g0 = -t dr R + (t / sin e) du H
// (docs/design.md#orientation).
// Checked with the centroid of asymmetric shapes (an eclipse crescent, a letter F)
// against that mapping, for suns in the south, north and east at 35 degrees.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/harness/sun_image_file.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr double kHeight = 1.5;
constexpr double kHole = 0.002;

/// Radiance-weighted mean offset (dr, du) of a shape.
glm::dvec2 shape_centroid(const sun::Shape& shape) {
    sun::KernelImage k = shape.rasterize(256, 4);
    glm::dvec2 c(0.0);
    for (int row = 0; row < k.n; ++row)
        for (int col = 0; col < k.n; ++col)
            c += k.at(row, col) * glm::dvec2(k.cell_dr(col), k.cell_du(row));
    return c;
}

struct Case {
    const char* name;
    double azimuth;
    sun::ShapeDesc shape;
};

sun::ShapeDesc eclipse(double dx, double dy) {
    sun::ShapeDesc d;
    d.kind = sun::ShapeKind::Eclipse;
    d.moon_dx_deg = dx;
    d.moon_dy_deg = dy;
    return d;
}

sun::ShapeDesc letter_f() {
    sun::ShapeDesc d;
    d.kind = sun::ShapeKind::Image;
    d.image = kmr::load_sun_image(std::string(KOMOREBI_TEST_DATA_DIR) + "/sun_F.png");
    return d;
}

} // namespace

class Orientation : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(Orientation, SpotFollowsThePointReflection) {
    const Case c = GetParam();
    const double elevation = 35;
    const sun::SunFrame sun = sun::make_sun_frame(elevation, c.azimuth);
    const sun::Shape shape = sun::Shape::create(c.shape);
    const sun::SpotPrediction spot = sun::predict_spot(sun, {0, kHeight, 0}, shape.desc().radius_deg);
    const glm::dvec2 delta = shape_centroid(shape);
    ASSERT_GT(glm::length(delta), 0.1 * shape.half_extent()) << "the shape must be off-centre to test anything";
    const glm::dvec3 expected = spot.centre - spot.t * delta.x * sun.R + (spot.t / sun.L.y) * delta.y * spot.H;

    const double reach = 2.2 * spot.semi_along + kHole;
    test::GroundRequest q;
    q.shape = c.shape;
    q.elevation = elevation;
    q.azimuth = c.azimuth;
    q.rect = {spot.centre.x - reach, spot.centre.z - reach, spot.centre.x + reach, spot.centre.z + reach};
    q.width = q.height = 128;
    const scene::Scene plate =
        scene::pinhole_plate(float(kHeight), 0.5f, {scene::HoleShape::Square, float(kHole), 0, 0});
    FloatImage v = test::render_ground(*ctx, plate, q);
    const test::SpotMoments m = test::moments(v, q.rect);
    const double texel = q.rect.width() / q.width;
    EXPECT_NEAR(m.centroid.x, expected.x, texel) << "x: geometric centre " << spot.centre.x;
    EXPECT_NEAR(m.centroid.y, expected.z, texel) << "z: geometric centre " << spot.centre.z;
    // The displacement from the disk's centre must point the predicted way, not only be
    // near it: a mirrored or rotated image would put it on the other side.
    const glm::dvec2 shift(m.centroid.x - spot.centre.x, m.centroid.y - spot.centre.z);
    const glm::dvec2 predicted(expected.x - spot.centre.x, expected.z - spot.centre.z);
    EXPECT_GT(glm::dot(shift, predicted) / (glm::length(shift) * glm::length(predicted)), 0.95);
}

INSTANTIATE_TEST_SUITE_P(Suns, Orientation,
                         ::testing::Values(Case{"south_moon_right", 180, eclipse(0.14, 0.0)},
                                           Case{"south_moon_up", 180, eclipse(0.0, 0.14)},
                                           Case{"north_moon_right", 0, eclipse(0.14, 0.05)},
                                           Case{"east_moon_left_down", 90, eclipse(-0.12, -0.08)},
                                           Case{"south_F", 180, letter_f()}, Case{"north_F", 0, letter_f()},
                                           Case{"east_F", 90, letter_f()}),
                         [](const auto& p) { return std::string(p.param.name); });
