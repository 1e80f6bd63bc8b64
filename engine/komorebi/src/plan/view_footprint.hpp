#pragma once
// The part of the ground a camera (komorebi/view.hpp) sees: the receivers that matter when
// the module is fitted to the view rather than to a fixed rectangle.

#include "komorebi/settings.hpp"
#include "komorebi/view.hpp"

#include <glm/glm.hpp>
#include <optional>

namespace kmr {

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

} // namespace kmr
