#include "walk_settings.hpp"

#include <algorithm>

namespace kmr::walkthrough {

WalkSettings settings_from(const Options& o) {
    WalkSettings s;
    s.sun.time = o.time;
    s.sun.place = o.place;
    if (o.sun_elevation) {
        s.sun.use_clock = false;
        s.sun.elevation_deg = *o.sun_elevation;
        s.sun.azimuth_deg = *o.sun_azimuth;
    }
    update_sun_position(s.sun);
    s.sun.shape = o.sun_shape == "eclipse" ? SunShapeChoice::Eclipse
                  : o.sun_shape == "star"  ? SunShapeChoice::Star
                                           : SunShapeChoice::Disk;
    s.sun.eclipse_percent = o.eclipse_percent;
    s.wind.strength = o.wind;
    s.method = o.method;
    s.ground_map = o.ground_map;
    return s;
}

DappledSettings dappled_settings(const WalkSettings& s, double seconds) {
    DappledSettings d;
    d.sun_elevation_deg = s.sun.elevation_deg;
    d.sun_azimuth_deg = s.sun.azimuth_deg;
    d.method = s.method;
    d.layers = s.layers;
    d.separable.rank = s.separable_rank;
    // The cascades fit their own receivers; ground_map sets the finest level's texel.
    d.ground_texel = kGroundMapMetres / s.ground_map;
    d.wind = make_wind_gpu(s.wind, seconds);
    return d;
}

CascadeOptions cascade_options(const Options& options) {
    CascadeOptions c;
    c.level_cache = options.level_cache;
    c.wind_refresh = options.wind_refresh;
    return c;
}

} // namespace kmr::walkthrough
