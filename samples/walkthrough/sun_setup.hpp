#pragma once
// The sun as the HUD and the command line describe it: a clock (date, time, zone, place)
// through the solar position, or a fixed elevation and azimuth; and its shape (disk, a
// partial eclipse by percentage, or the star image of samples/assets).

#include "komorebi/sun/shape.hpp"
#include "komorebi/sun/solar_position.hpp"

#include <string>

namespace kmr::walkthrough {

enum class SunShapeChoice { Disk, Eclipse, Star };

struct SunSettings {
    bool use_clock = true; ///< false: elevation and azimuth as set
    sun::CivilTime time;
    sun::Observer place;
    double elevation_deg = 60.0; ///< the result of the clock when use_clock
    double azimuth_deg = 180.0;
    SunShapeChoice shape = SunShapeChoice::Disk;
    double eclipse_percent = 60.0; ///< share of the sun's disk the moon hides, [0, 100)
};

/// Fills elevation and azimuth from the clock when `use_clock`.
void update_sun_position(SunSettings& sun);

/// The shape to build: the star reads `dir`/sun_star.png; the eclipse puts the
/// moon (same radius) toward the upper right, as far out as hides `eclipse_percent`.
sun::ShapeDesc shape_desc(const SunSettings& sun, const std::string& dir);

/// samples/assets (compiled in), where the star-shaped sun lives.
const char* assets_dir();

/// Distance between the centres of two disks of radius r that overlap by `fraction` of
/// one disk's area (bisection on the lens area), in r's units.
double overlap_distance(double fraction, double r);

} // namespace kmr::walkthrough
