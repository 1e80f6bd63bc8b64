#include "stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kmr::walkthrough {

namespace {

sun::SunFrame frame_for(double elevation, double azimuth) {
    return sun::make_sun_frame(std::clamp(elevation, -90.0, 90.0), azimuth);
}

} // namespace

Stage::Stage(const SunSettings& sun, const std::string& scene_path, const std::string& ground_plane)
    : scene_(samples::load_scene(scene_path)) {
    if (samples::apply_ground_plane(scene_, ground_plane))
        std::fprintf(stderr,
                     "note: the scene has no ground of its own: the ground plane y = 0 is drawn as a receiver\n");
    canopy_ = samples::canopy_view(scene_, frame_for(sun.elevation_deg, sun.azimuth_deg));
    origin_ = glm::dvec3(std::round(canopy_.focus.x), 0.0, std::round(canopy_.focus.z));
}

} // namespace kmr::walkthrough
