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

/// Near and far planes of the views the samples render (metres).
constexpr double kViewNear = 0.05, kViewFar = 500.0;

/// World -> Vulkan clip space (y down, depth in [0, 1]) of `camera` seen with `aspect`,
/// relative to `origin` (positions are given minus origin). reversed_z puts depth 1 at the
/// near plane and 0 at the far one: fp32 depth then keeps about the same relative
/// precision at every distance.
glm::dmat4 view_projection(const Camera& camera, double aspect, bool reversed_z, glm::dvec3 origin = glm::dvec3(0.0));

} // namespace kmr
