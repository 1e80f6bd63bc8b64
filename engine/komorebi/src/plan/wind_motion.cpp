#include "plan/wind_motion.hpp"

#include "komorebi/limits.h"
#include "wind_model.h"

#include <algorithm>
#include <cmath>

namespace kmr {

namespace {

/// Angular frequency (radians per second) of `cycles` whole cycles per wind period.
double omega(double cycles) {
    return 2.0 * M_PI * std::round(cycles) / KOMOREBI_WIND_PERIOD;
}

/// |dir + rise * up| and |up + twist * across| for unit dir, up and across.
const double kBendLength = std::hypot(1.0, KOMOREBI_WIND_BEND_RISE);
const double kFlapLength = std::hypot(1.0, KOMOREBI_WIND_TWIST);

/// Metres the lean, sway and bend move a twig tip across the ground at most (strength 1).
double sideways_reach(double strength) {
    return strength * (KOMOREBI_WIND_LEAN + KOMOREBI_WIND_SWAY_ALONG + KOMOREBI_WIND_SWAY_ACROSS +
                       KOMOREBI_WIND_BEND * kBendLength);
}

} // namespace

double wind_reach_bound(const WindGpu& wind) {
    const double strength = wind.dir_strength.z, flutter = wind.dir_strength.w;
    const double side = sideways_reach(strength);
    // wind.glsl: the gust envelope is at most 1; an arc's drop is |move_xz|^2 / 2 / max(r, 0.5).
    const double flap = flutter * strength * KOMOREBI_WIND_FLUTTER * (1.0 + KOMOREBI_WIND_FLAP2) * kFlapLength;
    return side + side * side + flap;
}

double wind_speed_bound(const WindGpu& wind) {
    const double strength = wind.dir_strength.z, flutter = wind.dir_strength.w;
    if (strength == 0.0) return 0.0;
    const double g = std::max(1.0, double(wind.time_gust.y));
    // d(gust)/dt for gust = floor + swing (0.5 + 0.5 sin) (0.6 + 0.4 sin), each factor <= 1.
    const double gust_rate = KOMOREBI_WIND_GUST_SWING * (0.5 * omega(g) + 0.4 * omega(2.0 * g + 1.0));
    // The lean goes with gust^2, the sways and the bend with gust (<= 1) times their own sines.
    const double lean = 2.0 * KOMOREBI_WIND_LEAN * gust_rate;
    const double along = KOMOREBI_WIND_SWAY_ALONG * (gust_rate + omega(KOMOREBI_WIND_SWAY_ALONG_CYCLES));
    const double across = KOMOREBI_WIND_SWAY_ACROSS * (gust_rate + omega(KOMOREBI_WIND_SWAY_ACROSS_CYCLES));
    const double bend = KOMOREBI_WIND_BEND * kBendLength * (gust_rate + omega(KOMOREBI_WIND_BEND_CYCLES));
    const double side_speed = strength * (lean + along + across + bend);
    // The arc's drop |m|^2 / 2 / max(r, 0.5) changes at most |m| |m'| / 0.5.
    const double drop = 2.0 * sideways_reach(strength) * side_speed;
    const double flap = flutter * strength * KOMOREBI_WIND_FLUTTER * kFlapLength *
                        (omega(KOMOREBI_WIND_FLAP_CYCLES) + KOMOREBI_WIND_FLAP2 * omega(KOMOREBI_WIND_FLAP2_CYCLES) +
                         (1.0 + KOMOREBI_WIND_FLAP2) * gust_rate);
    return side_speed + drop + flap;
}

double wind_motion_bound(const WindGpu& a, const WindGpu& b) {
    double dt = std::abs(double(a.time_gust.x) - double(b.time_gust.x));
    dt = std::min(dt, KOMOREBI_WIND_PERIOD - dt); // the motion is periodic
    return std::min(wind_speed_bound(b) * dt, 2.0 * wind_reach_bound(b));
}

} // namespace kmr
