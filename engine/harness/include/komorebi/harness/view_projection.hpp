#pragma once
// The projection of the views our apps render (a host has its own camera and projection).

#include "komorebi/view.hpp"

#include <glm/glm.hpp>

namespace kmr {

/// Near and far planes of the views the samples render (metres).
constexpr double kViewNear = 0.05, kViewFar = 500.0;

/// World -> Vulkan clip space (y down, depth in [0, 1]) of `camera` seen with `aspect`,
/// relative to `origin` (positions are given minus origin). reversed_z puts depth 1 at the
/// near plane and 0 at the far one: fp32 depth then keeps about the same relative
/// precision at every distance.
glm::dmat4 view_projection(const Camera& camera, double aspect, bool reversed_z, glm::dvec3 origin = glm::dvec3(0.0));

} // namespace kmr
