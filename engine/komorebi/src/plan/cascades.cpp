#include "plan/cascades.hpp"

#include "komorebi/base/error.hpp"
#include "plan/view_footprint.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace kmr {

namespace {
/// The receiver rectangles snap outward to a world grid of this many of the level's texels.
constexpr double kReceiverGridTexels = 32.0;
} // namespace

std::vector<CascadeLevel> plan_cascades(const Camera& camera, double aspect, uint32_t view_height,
                                        double finest_ground_texel, const CascadeScene& scene,
                                        const CascadeOptions& o) {
    if (o.levels < 1 || o.levels > CascadeOptions::kMaxLevels)
        throw InputError("cascades: levels must lie in [1, " + std::to_string(CascadeOptions::kMaxLevels) + "], got " +
                         std::to_string(o.levels));
    if (!(o.first_distance > 0.0) || !(o.max_distance >= o.first_distance) || !std::isfinite(o.max_distance))
        throw InputError("cascades: need 0 < first_distance <= max_distance (finite)");
    if (!(o.far_field_distance >= 0.0) || !std::isfinite(o.far_field_distance))
        throw InputError("cascades: far_field_distance must be >= 0 metres (0: no far field) and finite");
    if (!(o.cache_motion_texels >= 0.0) || !std::isfinite(o.cache_motion_texels))
        throw InputError("cascades: cache_motion_texels must be >= 0 texels and finite");
    for (uint32_t refresh : o.wind_refresh)
        if (refresh < 1 || refresh > CascadeOptions::kMaxWindRefresh)
            throw InputError("cascades: wind_refresh must lie in [1, " +
                             std::to_string(CascadeOptions::kMaxWindRefresh) + "] frames, got " +
                             std::to_string(refresh));
    if (o.still_casters_from < 0 || o.still_casters_from > CascadeOptions::kMaxLevels)
        throw InputError("cascades: still_casters_from must lie in [0, " + std::to_string(CascadeOptions::kMaxLevels) +
                         "], got " + std::to_string(o.still_casters_from));
    if (!(finest_ground_texel > 0.0) || !(aspect > 0.0) || view_height == 0)
        throw InputError("cascades: the ground texel, the aspect and the view height must be positive");
    if (!(scene.sun_direction.y > 0.0) || !(scene.top >= scene.bottom))
        throw InputError("cascades: need the sun above the horizon and bottom <= top");

    // Radians per pixel at the centre of the view.
    const double pixel = 2.0 * std::tan(camera.vertical_fov_deg * M_PI / 360.0) / double(view_height);
    const double ratio = o.levels > 1 ? std::pow(o.max_distance / o.first_distance, 1.0 / (o.levels - 1)) : 1.0;
    std::vector<CascadeLevel> levels;
    for (int k = 0; k < o.levels; ++k) {
        const double distance = o.levels > 1 ? o.first_distance * std::pow(ratio, k) : o.max_distance;
        const std::optional<GroundRect> seen =
            view_light_footprint(camera, aspect, distance, scene.sun_direction, scene.bottom, scene.top);
        if (!seen) break;
        CascadeLevel level;
        level.distance = distance;
        level.ground_texel = std::max(finest_ground_texel, pixel * distance);
        const double grid = kReceiverGridTexels * level.ground_texel;
        // The window holds what the view sees within `distance`: within a cylinder of that
        // radius around the eye, between the casters' heights, whichever way it looks. Along
        // R (horizontal) that spans 2 distance, along U 2 distance sin(e) plus the heights'
        // cos(e); the receivers' snapping may add a grid step on either side.
        const glm::dvec3& L = scene.sun_direction;
        const double across = 2.0 * distance + 2.0 * grid;
        level.stable_extent = std::max(across, across * L.y + (scene.top - scene.bottom) * std::hypot(L.x, L.z));
        level.receivers = {std::floor(seen->x0 / grid) * grid, std::floor(seen->z0 / grid) * grid,
                           std::ceil(seen->x1 / grid) * grid, std::ceil(seen->z1 / grid) * grid};
        levels.push_back(level);
    }
    return levels;
}

} // namespace kmr
