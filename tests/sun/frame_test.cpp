// Sun direction, observer frame and flat-ground spot geometry vs the formulas and worked
// numbers of docs/design.md#world-and-sun-direction and docs/design.md#spot-on-flat-ground.
#include "komorebi/base/error.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace {

using kmr::sun::make_sun_frame;
using kmr::sun::predict_spot;

void expect_vec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(SunFrame, KnownDirections) {
    expect_vec(make_sun_frame(90, 0).L, {0, 1, 0});
    expect_vec(make_sun_frame(90, 137).L, {0, 1, 0});
    expect_vec(make_sun_frame(0, 0).L, {0, 0, -1});  // north = -Z
    expect_vec(make_sun_frame(0, 90).L, {1, 0, 0});  // east = +X
    expect_vec(make_sun_frame(0, 180).L, {0, 0, 1}); // south
    expect_vec(make_sun_frame(0, 270).L, {-1, 0, 0});
    const double s = std::sqrt(0.5);
    expect_vec(make_sun_frame(45, 180).L, {0, s, s});
}

TEST(SunFrame, ObserverAxes) {
    // Facing north at the horizon: right is east, up is the zenith.
    const auto n = make_sun_frame(0, 0);
    expect_vec(n.R, {1, 0, 0});
    expect_vec(n.U, {0, 1, 0});
    // Facing south: right is west.
    expect_vec(make_sun_frame(30, 180).R, {-1, 0, 0});
    // At the zenith the frame is still defined by the azimuth.
    const auto z = make_sun_frame(90, 180);
    expect_vec(z.R, {-1, 0, 0});
    expect_vec(z.U, {0, 0, -1});
}

TEST(SunFrame, OrthonormalRightHanded) {
    for (double e : {-30.0, 0.0, 0.5, 15.0, 45.0, 89.999, 90.0})
        for (double a : {0.0, 33.0, 90.0, 181.0, 359.0}) {
            const auto f = make_sun_frame(e, a);
            EXPECT_NEAR(glm::length(f.L), 1.0, 1e-12);
            EXPECT_NEAR(glm::length(f.R), 1.0, 1e-12);
            EXPECT_NEAR(glm::length(f.U), 1.0, 1e-12);
            EXPECT_NEAR(glm::dot(f.R, f.L), 0.0, 1e-12);
            EXPECT_NEAR(glm::dot(f.U, f.L), 0.0, 1e-12);
            EXPECT_NEAR(glm::dot(f.U, f.R), 0.0, 1e-12);
            expect_vec(f.U, glm::cross(f.R, f.L));
            expect_vec(glm::cross(f.R, f.U), -f.L); // camera: right x up = backward
            EXPECT_NEAR(f.R.y, 0.0, 1e-15);
            EXPECT_GE(f.U.y, -1e-12); // up leans toward the zenith
        }
}

TEST(SunFrame, AzimuthWraps) {
    const auto ref0 = make_sun_frame(40, 0);
    for (double a : {360.0, -720.0, 720.0}) {
        const auto f = make_sun_frame(40, a);
        expect_vec(f.L, ref0.L);
        expect_vec(f.R, ref0.R);
        EXPECT_GE(f.azimuth_deg, 0.0);
        EXPECT_LT(f.azimuth_deg, 360.0);
    }
    // 1e6 deg = 2777 turns + 280 deg.
    const auto big = make_sun_frame(40, 1e6);
    EXPECT_NEAR(big.azimuth_deg, 280.0, 1e-9);
    expect_vec(big.L, make_sun_frame(40, 280).L, 1e-12);
    expect_vec(make_sun_frame(40, -1e-20).L, ref0.L);
}

TEST(SunFrame, RejectsBadAngles) {
    auto msg = [](double e, double a) {
        try {
            make_sun_frame(e, a);
        } catch (const kmr::InputError& err) {
            return std::string(err.what());
        }
        return std::string();
    };
    EXPECT_NE(msg(NAN, 0).find("elevation"), std::string::npos);
    EXPECT_NE(msg(90.5, 0).find("elevation"), std::string::npos);
    EXPECT_NE(msg(-91, 0).find("[-90, 90]"), std::string::npos);
    EXPECT_NE(msg(30, INFINITY).find("azimuth"), std::string::npos);
    EXPECT_NE(msg(30, NAN).find("azimuth"), std::string::npos);
}

TEST(SunFrame, DirectionOffsets) {
    const auto f = make_sun_frame(35, 120);
    const double d = 0.004;
    const auto dir = f.direction(d, 0);
    EXPECT_NEAR(std::acos(glm::dot(dir, f.L)), std::atan(d), 1e-12);
    EXPECT_GT(glm::dot(dir, f.R), 0.0);
    EXPECT_GT(glm::dot(f.direction(0, d), f.U), 0.0);
}

TEST(SpotPrediction, WorkedNumbers) {
    // docs/design.md#spot-on-flat-ground: h = 5 m, e = 90 -> 4.7 cm diameter (the thesis's 4.6 cm).
    const auto z = predict_spot(make_sun_frame(90, 0), {0, 5, 0});
    EXPECT_NEAR(2 * z.semi_across, 0.04653, 1e-4);
    EXPECT_NEAR(z.semi_along, z.semi_across, 1e-12);
    EXPECT_NEAR(z.centre_offset, 0.0, 1e-12);
    // e = 15 -> 18 cm x 70 cm, 18.7 m from the trunk.
    const auto low = predict_spot(make_sun_frame(15, 180), {1, 5, 2});
    EXPECT_NEAR(2 * low.semi_across, 0.18, 0.005);
    EXPECT_NEAR(2 * low.semi_along, 0.70, 0.01);
    EXPECT_NEAR(low.centre_offset, 5.0 / std::tan(15.0 * M_PI / 180.0), 1e-9);
    EXPECT_NEAR(low.centre_offset, 18.66, 0.01);
    EXPECT_NEAR(low.t, 5.0 / std::sin(15.0 * M_PI / 180.0), 1e-9);
    // Sun due south: H = +Z, the spot lies north of the gap.
    expect_vec(low.H, {0, 0, 1});
    expect_vec(low.centre, {1, 0, 2 - low.centre_offset}, 1e-9);
}

TEST(SpotPrediction, RejectsLowSunAndBadHeight) {
    EXPECT_THROW(predict_spot(make_sun_frame(0, 0), {0, 5, 0}), kmr::InputError);
    EXPECT_THROW(predict_spot(make_sun_frame(-5, 0), {0, 5, 0}), kmr::InputError);
    EXPECT_THROW(predict_spot(make_sun_frame(45, 0), {0, 0, 0}), kmr::InputError);
}

} // namespace
