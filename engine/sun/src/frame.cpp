#include "komorebi/sun/frame.hpp"

#include "komorebi/base/error.hpp"

#include <cmath>
#include <string>

namespace kmr::sun {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

} // namespace

glm::dvec3 SunFrame::direction(double dr, double du) const {
    return glm::normalize(L + dr * R + du * U);
}

SunFrame make_sun_frame(double elevation_deg, double azimuth_deg) {
    if (!std::isfinite(elevation_deg) || elevation_deg < -90.0 || elevation_deg > 90.0)
        throw InputError("elevation: must be a finite angle in [-90, 90] degrees, got " +
                         std::to_string(elevation_deg));
    if (!std::isfinite(azimuth_deg))
        throw InputError("azimuth: must be a finite angle in degrees, got " + std::to_string(azimuth_deg));
    // Reduce in double before the trig so 1e6 degrees gives the same frame as 280.
    double a = std::fmod(azimuth_deg, 360.0);
    if (a < 0.0) a += 360.0;
    if (a >= 360.0) a -= 360.0; // fmod of a tiny negative can round up to 360

    const double ar = a * kDegToRad;
    const double er = elevation_deg * kDegToRad;
    SunFrame f;
    f.elevation_deg = elevation_deg;
    f.azimuth_deg = a;
    f.L = glm::normalize(glm::dvec3(std::sin(ar) * std::cos(er), std::sin(er), -std::cos(ar) * std::cos(er)));
    f.R = glm::dvec3(std::cos(ar), 0.0, std::sin(ar));
    f.U = glm::normalize(glm::cross(f.R, f.L));
    return f;
}

SpotPrediction predict_spot(const SunFrame& frame, const glm::dvec3& gap, double radius_deg) {
    if (!frame.above_horizon())
        throw InputError("elevation: the sun must be above the horizon (> 0 degrees) to cast a "
                         "spot, got " +
                         std::to_string(frame.elevation_deg));
    if (!(gap.y > 0.0)) throw InputError("gap height: must be > 0 metres, got " + std::to_string(gap.y));
    const double ar = frame.azimuth_deg * kDegToRad;
    const double sin_e = frame.L.y;
    const double tan_alpha = std::tan(radius_deg * kDegToRad);

    SpotPrediction p;
    p.H = glm::dvec3(std::sin(ar), 0.0, -std::cos(ar));
    p.t = gap.y / sin_e;
    // h / tan e, written via the horizontal length of L so e = 90 gives exactly 0.
    p.centre_offset = gap.y * std::sqrt(frame.L.x * frame.L.x + frame.L.z * frame.L.z) / sin_e;
    p.centre = glm::dvec3(gap.x, 0.0, gap.z) - p.centre_offset * p.H;
    p.semi_across = p.t * tan_alpha;
    p.semi_along = p.t * tan_alpha / sin_e;
    return p;
}

} // namespace kmr::sun
