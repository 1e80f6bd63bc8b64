// Solar position against published values: NREL's SPA paper (Reda & Andreas 2008, the
// worked example of its appendix A.5) and the NOAA solar position calculator.

#include "komorebi/base/error.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/solar_position.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <string>

namespace kmr::sun {
namespace {

/// Angular difference folded into [-180, 180].
double angle_diff(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d < -180.0) d += 360.0;
    return d;
}

// SPA appendix A.5: Golden, Colorado, 17 October 2003 12:30:30 local (UTC-7), 1830.14 m,
// 820 mbar, 11 C. Topocentric zenith 50.11162 deg (refraction included), azimuth
// 194.34024 deg (eastward from north); before refraction the elevation is 39.872046
// (its table A5.2: e0 = 39.872046, refraction 0.016332, e = 39.888378).
TEST(SolarPosition, SpaPaperExample) {
    const CivilTime t{2003, 10, 17, 12, 30, 30.0, -7.0};
    Observer o{39.742476, -105.1786, 1830.14, 820.0, 11.0, true};
    const SolarPosition p = solar_position(t, o);
    EXPECT_NEAR(p.zenith_deg(), 50.11162, 0.01);
    EXPECT_NEAR(angle_diff(p.azimuth_deg, 194.34024), 0.0, 0.01);
    o.refraction = false;
    EXPECT_NEAR(solar_position(t, o).elevation_deg, 39.872046, 0.005);
}

// NOAA solar position calculator (gml.noaa.gov/grad/solcalc), as quoted in ESA's
// BEAM/s1tbx SunPositionCalculatorTest: lat 55 N, lon 10 E, UTC, to two decimals.
TEST(SolarPosition, NoaaCalculatorValues) {
    const Observer o{55.0, 10.0, 0.0, 1013.25, 10.0, true};
    const SolarPosition a = solar_position({2002, 7, 1, 12, 0, 0.0, 0.0}, o);
    EXPECT_NEAR(a.zenith_deg(), 32.59, 0.03);
    EXPECT_NEAR(angle_diff(a.azimuth_deg, 195.57), 0.0, 0.03);
    const SolarPosition b = solar_position({2004, 9, 1, 14, 0, 0.0, 0.0}, o);
    EXPECT_NEAR(b.zenith_deg(), 56.69, 0.03);
    EXPECT_NEAR(angle_diff(b.azimuth_deg, 229.67), 0.0, 0.03);
}

// The same instant written in two time zones gives the same sun.
TEST(SolarPosition, TimeZoneIsOnlyAnOffset) {
    const Observer o{35.68, 139.69}; // Tokyo
    const SolarPosition local = solar_position({2024, 6, 21, 10, 0, 0.0, 9.0}, o);
    const SolarPosition utc = solar_position({2024, 6, 21, 1, 0, 0.0, 0.0}, o);
    const SolarPosition west = solar_position({2024, 6, 20, 15, 0, 0.0, -10.0}, o);
    EXPECT_NEAR(local.julian_day, utc.julian_day, 1e-9);
    EXPECT_NEAR(local.elevation_deg, utc.elevation_deg, 1e-9);
    EXPECT_NEAR(west.azimuth_deg, utc.azimuth_deg, 1e-9);
}

// Sanity of the convention: morning sun in the east, afternoon in the west, noon in the
// south for northern mid-latitudes and in the north for southern ones; midnight below.
TEST(SolarPosition, AzimuthConvention) {
    const Observer kyoto{35.0116, 135.7681};
    const CivilTime day{2024, 6, 21, 0, 0, 0.0, 9.0};
    EXPECT_LT(solar_position(at_time_of_day(day, 8.0), kyoto).azimuth_deg, 120.0);
    EXPECT_GT(solar_position(at_time_of_day(day, 16.0), kyoto).azimuth_deg, 240.0);
    EXPECT_NEAR(solar_position(at_time_of_day(day, 11.97), kyoto).azimuth_deg, 180.0, 6.0);
    EXPECT_LT(solar_position(at_time_of_day(day, 0.0), kyoto).elevation_deg, -20.0);
    const Observer sydney{-33.87, 151.21};
    const double noon = angle_diff(solar_position({2024, 12, 21, 11, 55, 0.0, 10.0}, sydney).azimuth_deg, 0.0);
    EXPECT_LT(std::abs(noon), 40.0);
    // Feeds make_sun_frame directly.
    const SolarPosition p = solar_position(at_time_of_day(day, 10.0), kyoto);
    const SunFrame f = make_sun_frame(p.elevation_deg, p.azimuth_deg);
    EXPECT_GT(f.L.x, 0.0); // morning: toward the east (+X)
}

TEST(SolarPosition, TimeOfDayRoundTrip) {
    const CivilTime t = at_time_of_day({2024, 6, 21, 0, 0, 0.0, 2.0}, 10.5125);
    EXPECT_EQ(t.hour, 10);
    EXPECT_EQ(t.minute, 30);
    EXPECT_NEAR(t.second, 45.0, 1e-6);
    EXPECT_NEAR(time_of_day_hours(t), 10.5125, 1e-9);
    EXPECT_EQ(at_time_of_day(t, 24.0).hour, 0);
}

TEST(SolarPosition, BadInputsAreNamed) {
    const Observer o{};
    auto message = [&](CivilTime t, Observer obs) {
        try {
            solar_position(t, obs);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({2024, 13, 1, 0, 0, 0.0, 0.0}, o).find("month"), std::string::npos);
    EXPECT_NE(message({2023, 2, 29, 0, 0, 0.0, 0.0}, o).find("day"), std::string::npos);
    EXPECT_EQ(message({2024, 2, 29, 0, 0, 0.0, 0.0}, o), "no error");
    EXPECT_NE(message({2024, 4, 31, 0, 0, 0.0, 0.0}, o).find("day"), std::string::npos);
    EXPECT_NE(message({2024, 1, 1, 0, 60, 0.0, 0.0}, o).find("minute"), std::string::npos);
    EXPECT_NE(message({2024, 1, 1, 0, 0, 0.0, 15.0}, o).find("UTC offset"), std::string::npos);
    EXPECT_NE(message({}, {91.0, 0.0}).find("latitude"), std::string::npos);
    EXPECT_NE(message({}, {0.0, -181.0}).find("longitude"), std::string::npos);
}

} // namespace
} // namespace kmr::sun
