#pragma once
// A pinhole camera, and the part of the ground it sees: the receivers that matter when
// the module is fitted to the view rather than to a fixed rectangle.

#include "komorebi/light_space.hpp"

#include <glm/glm.hpp>
#include <optional>

namespace kmr {

/// A pinhole camera in world space (y up).
struct Camera {
    glm::dvec3 position{0, 6, 14};
    glm::dvec3 target{0, 0, 0};
    double vertical_fov_deg = 50.0;
};

/// The ground rectangle (y = 0) holding every ground point the camera sees within
/// `max_distance` metres: the view frustum's corner and edge rays cut with the ground,
/// rays that miss it (above the horizon) cut at max_distance. nullopt when the camera
/// sees no ground at all (it looks up, or sits below the ground).
std::optional<GroundRect> view_ground_rect(const Camera& camera, double aspect, double max_distance);

/// The ground rectangle (y = 0) whose light columns (lines along the sun direction `L`,
/// L.y > 0) pass through every surface the camera sees within `max_distance` metres at
/// heights in [bottom, top]: the frustum's border rays, cut at the ground y = bottom, at
/// y = top and at max_distance, each point carried along L down to y = 0. A table top, a
/// trunk or a hillside the camera sees then lies over this rectangle in the sun's view,
/// as the ground does. nullopt when the camera sees nothing within [bottom, top].
std::optional<GroundRect> view_light_footprint(const Camera& camera, double aspect, double max_distance,
                                               const glm::dvec3& L, double bottom, double top);

/// Near and far planes of the views the samples render (metres).
constexpr double kViewNear = 0.05, kViewFar = 500.0;

/// World -> Vulkan clip space (y down, depth in [0, 1]) of `camera` seen with `aspect`,
/// relative to `origin` (positions are given minus origin). reversed_z puts depth 1 at the
/// near plane and 0 at the far one: fp32 depth then keeps about the same relative
/// precision at every distance.
glm::dmat4 view_projection(const Camera& camera, double aspect, bool reversed_z, glm::dvec3 origin = glm::dvec3(0.0));

} // namespace kmr
