// WindSettings -> WindGpu and the double-precision time wrap, without a device.

#include "komorebi/base/error.hpp"
#include "komorebi/settings.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace kmr {
namespace {

TEST(WindSettings, TimeWrapsInDouble) {
    EXPECT_EQ(wrap_wind_time(0.0), 0.0);
    EXPECT_DOUBLE_EQ(wrap_wind_time(kWindPeriod + 1.25), 1.25);
    EXPECT_DOUBLE_EQ(wrap_wind_time(-1.0), kWindPeriod - 1.0);
    EXPECT_EQ(wrap_wind_time(kWindPeriod), 0.0);
    // 30 days and a bit: the wrapped time keeps sub-microsecond resolution.
    const double month = 30.0 * 86400.0;
    EXPECT_NEAR(wrap_wind_time(month + 1.0 / 60.0), 1.0 / 60.0, 1e-9);
    for (double t : {-1e-300, -1e-17, 1e9 + 0.5, 7.0 * kWindPeriod - 1e-12}) {
        const double w = wrap_wind_time(t);
        EXPECT_GE(w, 0.0);
        EXPECT_LT(w, kWindPeriod);
    }
}

TEST(WindSettings, PacksDirectionStrengthFlutterAndGusts) {
    WindSettings s;
    s.strength = 0.7;
    s.direction_deg = 270.0; // a west wind blows toward the east, +X
    s.flutter = 0.5;
    s.gust_frequency_hz = 0.05;
    const WindGpu w = make_wind_gpu(s, 130.0);
    EXPECT_NEAR(w.dir_strength.x, 1.0f, 1e-6f);
    EXPECT_NEAR(w.dir_strength.y, 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(w.dir_strength.z, 0.7f);
    EXPECT_FLOAT_EQ(w.dir_strength.w, 0.5f);
    EXPECT_FLOAT_EQ(w.time_gust.x, 10.0f);
    EXPECT_FLOAT_EQ(w.time_gust.y, 6.0f); // 0.05 Hz x 120 s
    // A north wind blows south (+Z); gusts never drop below one cycle per period.
    s.direction_deg = 0.0;
    s.gust_frequency_hz = 0.0;
    const WindGpu n = make_wind_gpu(s, 0.0);
    EXPECT_NEAR(n.dir_strength.x, 0.0f, 1e-6f);
    EXPECT_NEAR(n.dir_strength.y, 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(n.time_gust.y, 1.0f);
    // Still air is exactly zero strength.
    s.strength = 0.0;
    EXPECT_EQ(make_wind_gpu(s, 5.0).dir_strength.z, 0.0f);
}

TEST(WindSettings, BadValuesAreNamed) {
    auto message = [](WindSettings s, double t) {
        try {
            make_wind_gpu(s, t);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    WindSettings s;
    s.strength = -1.0;
    EXPECT_NE(message(s, 0.0).find("strength"), std::string::npos);
    s = {};
    s.flutter = NAN;
    EXPECT_NE(message(s, 0.0).find("flutter"), std::string::npos);
    s = {};
    s.gust_frequency_hz = INFINITY;
    EXPECT_NE(message(s, 0.0).find("gust"), std::string::npos);
    EXPECT_NE(message({}, NAN).find("time"), std::string::npos);
}

} // namespace
} // namespace kmr
