#include "stage.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::walkthrough {

namespace {

sun::SunFrame frame_for(double elevation, double azimuth) {
    return sun::make_sun_frame(std::clamp(elevation, -90.0, 90.0), azimuth);
}

} // namespace

Stage::Stage(const SunSettings& sun) : scene_(samples::load_scene("")) {
    canopy_ = samples::canopy_view(scene_, frame_for(sun.elevation_deg, sun.azimuth_deg));
    origin_ = glm::dvec3(std::round(canopy_.focus.x), 0.0, std::round(canopy_.focus.z));
}

const GroundRect& Stage::footprint(double elevation, double azimuth) {
    if (elevation != footprint_sun_[0] || azimuth != footprint_sun_[1]) {
        footprint_ = samples::shadow_footprint(scene_, frame_for(elevation, azimuth));
        footprint_sun_[0] = elevation, footprint_sun_[1] = azimuth;
    }
    return footprint_;
}

} // namespace kmr::walkthrough
