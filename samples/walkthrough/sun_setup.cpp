#include "sun_setup.hpp"

#include "komorebi/harness/sun_image_file.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::walkthrough {

const char* assets_dir() {
    return KOMOREBI_ASSETS_DIR;
}

void update_sun_position(SunSettings& s) {
    if (!s.use_clock) return;
    const sun::SolarPosition p = sun::solar_position(s.time, s.place);
    s.elevation_deg = p.elevation_deg;
    s.azimuth_deg = p.azimuth_deg;
}

double overlap_distance(double fraction, double r) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    // Lens area of two radius-r disks d apart, as a share of one disk; falls from 1 to 0.
    auto share = [r](double d) {
        const double x = std::clamp(d / (2.0 * r), 0.0, 1.0);
        return (2.0 * std::acos(x) - 2.0 * x * std::sqrt(1.0 - x * x)) / M_PI;
    };
    double lo = 0.0, hi = 2.0 * r;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (share(mid) > fraction ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

sun::ShapeDesc shape_desc(const SunSettings& s, const std::string& dir) {
    sun::ShapeDesc d;
    switch (s.shape) {
    case SunShapeChoice::Disk:
        break;
    case SunShapeChoice::Eclipse: {
        d.kind = sun::ShapeKind::Eclipse;
        const double offset = overlap_distance(std::clamp(s.eclipse_percent, 0.0, 99.0) / 100.0, d.radius_deg);
        d.moon_dx_deg = d.moon_dy_deg = offset / std::sqrt(2.0);
        break;
    }
    case SunShapeChoice::Star:
        d.kind = sun::ShapeKind::Image;
        d.image = kmr::load_sun_image(dir + "/sun_star.png");
        break;
    }
    return d;
}

} // namespace kmr::walkthrough
