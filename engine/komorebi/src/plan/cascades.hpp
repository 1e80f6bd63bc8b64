#pragma once
// Camera-centred cascades of the sun map: N nested levels, each fitted to the ground the
// camera sees within its distance, with a texel chosen from the pixel footprint it serves.
//
// Level k holds every surface seen within far_k metres of the eye (its light columns: a
// table top or a trunk as well as the ground under them), so a pixel finds
// its finest level by testing them in order (the view pass blends across each boundary).
// Distances grow geometrically from `first_distance` to `max_distance`; the texel is the
// larger of DappledSettings::ground_texel (the finest worth resolving: sun images under a
// few metres of canopy are a few centimetres across) and the pixel footprint (across the
// view) at the level's far edge, so every level costs about the same number of texels. The receiver
// rectangles snap outward to a grid of 32 texels: a camera moving by centimetres keeps
// every level's window, and the stable fit (LightSpaceRequest::stable_extent, sized by each
// level's stable_extent) keeps the pattern still when it moves or turns.

#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/view.hpp"

#include <cstdint>
#include <vector>

namespace kmr {

/// What the sun and the scene add to the plan: the sun direction (toward the sun, L.y > 0)
/// and the heights between which receivers can be shaded (the casters' vertical extent).
struct CascadeScene {
    glm::dvec3 sun_direction{0, 1, 0};
    double bottom = 0.0, top = 10.0;
};

/// The levels for `camera` with a view of `view_height` pixels and aspect `aspect`, each
/// fitted to the light footprint of what it sees (view_light_footprint); fewer than
/// options.levels when the camera sees nothing within the casters' heights (none at all:
/// empty). Throws kmr::InputError for options out of range or a non-positive texel.
std::vector<CascadeLevel> plan_cascades(const Camera& camera, double aspect, uint32_t view_height,
                                        double finest_ground_texel, const CascadeScene& scene,
                                        const CascadeOptions& options = {});

} // namespace kmr
