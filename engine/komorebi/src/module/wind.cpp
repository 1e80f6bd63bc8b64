#include "komorebi/base/error.hpp"
#include "komorebi/settings.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr {

namespace {

void check(double value, const char* name) {
    if (!std::isfinite(value) || value < 0.0)
        throw InputError(std::string("wind ") + name + ": " + std::to_string(value) + " must be a finite number >= 0");
}

} // namespace

double wrap_wind_time(double seconds) {
    double t = std::fmod(seconds, kWindPeriod);
    if (t < 0.0) t += kWindPeriod;
    return t >= kWindPeriod ? 0.0 : t; // fmod of a tiny negative can round up to the period
}

glm::dvec2 wind_heading(double direction_deg) {
    // Coming from azimuth a means blowing toward a + 180: -(sin a, -cos a) in (x, z).
    const double a = direction_deg * M_PI / 180.0;
    return {-std::sin(a), std::cos(a)};
}

WindGpu make_wind_gpu(const WindSettings& s, double seconds) {
    check(s.strength, "strength");
    check(s.gust_frequency_hz, "gust frequency");
    check(s.flutter, "flutter");
    if (!std::isfinite(s.direction_deg)) throw InputError("wind direction: must be a finite number");
    if (!std::isfinite(seconds)) throw InputError("wind time: must be a finite number");
    const glm::dvec2 heading = wind_heading(s.direction_deg);
    const double gust_cycles = std::max(1.0, std::round(s.gust_frequency_hz * kWindPeriod));
    WindGpu w;
    w.dir_strength = glm::vec4(float(heading.x), float(heading.y), float(s.strength), float(s.flutter));
    w.time_gust = glm::vec4(float(wrap_wind_time(seconds)), float(gust_cycles), 0.0f, 0.0f);
    return w;
}

} // namespace kmr
