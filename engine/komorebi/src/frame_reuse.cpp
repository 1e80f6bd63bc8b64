#include "komorebi/frame_reuse.hpp"

namespace kmr {

namespace {

bool same_rect(const GroundRect& a, const GroundRect& b) {
    return a.x0 == b.x0 && a.z0 == b.z0 && a.x1 == b.x1 && a.z1 == b.z1;
}

/// Wind moves the casters unless its strength is 0 (wind.glsl returns the rest position).
bool same_wind(const WindGpu& a, const WindGpu& b) {
    if (a.dir_strength.z == 0.0f && b.dir_strength.z == 0.0f) return true;
    return a.dir_strength == b.dir_strength && a.time_gust == b.time_gust;
}

} // namespace

bool same_visibility_inputs(const DappledSettings& a, const DappledSettings& b) {
    return a.sun_elevation_deg == b.sun_elevation_deg && a.sun_azimuth_deg == b.sun_azimuth_deg &&
           a.method == b.method && a.separable.rank == b.separable.rank &&
           a.separable.error_budget == b.separable.error_budget && a.layers == b.layers &&
           a.joint.enabled == b.joint.enabled && a.joint.error_budget == b.joint.error_budget &&
           a.joint.samples_per_axis == b.joint.samples_per_axis && a.pcss.blocker_taps == b.pcss.blocker_taps &&
           a.pcss.pcf_taps == b.pcss.pcf_taps && same_rect(a.receivers, b.receivers) &&
           a.ground_texel == b.ground_texel && a.sun_map_size == b.sun_map_size &&
           a.max_sun_map_size == b.max_sun_map_size && same_wind(a.wind, b.wind) && a.skip_unneeded == b.skip_unneeded;
}

} // namespace kmr
