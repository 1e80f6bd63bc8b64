#pragma once
// Wind as a user sets it, and what the shaders get (shaders/common/wind.glsl). The time
// the shaders see is wrapped here, in double, to [0, kWindPeriod): every frequency in
// wind.glsl is a whole number of cycles per period, so the motion is continuous across
// the wrap, and fp32 time never loses precision however long the program runs.

#include "komorebi/gpu_types.hpp"

namespace kmr {

/// Seconds after which the wind's motion repeats exactly (kWindPeriod in wind.glsl).
inline constexpr double kWindPeriod = 120.0;

/// What a user sets.
struct WindSettings {
    double strength = 1.0; ///< 0 = still (bit-for-bit constant frames); 1 = a fresh breeze, twig tips lean ~0.2 m
    double direction_deg = 270.0; ///< where the wind comes from, clockwise from north (270: a west wind, blowing east)
    double gust_frequency_hz = 0.05; ///< gusts per second, rounded to whole cycles per kWindPeriod (at least one)
    double flutter = 1.0;            ///< leaf flutter amount, 0 = leaves ride rigidly on their twigs
};

/// `seconds` wrapped to [0, kWindPeriod) in double (negative times wrap too).
double wrap_wind_time(double seconds);

/// The shader parameters for `settings` at simulation time `seconds`. Throws
/// kmr::InputError naming the field when a value is negative or not finite.
WindGpu make_wind_gpu(const WindSettings& settings, double seconds);

/// Unit vector (x, z) the wind blows toward for `direction_deg` (where it comes from).
glm::dvec2 wind_heading(double direction_deg);

} // namespace kmr
