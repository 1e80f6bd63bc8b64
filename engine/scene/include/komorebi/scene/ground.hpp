#pragma once
// Whether a scene brings its own ground, and a ground plane for scenes that do not (a
// lone tree from a glTF file casts its shadow on nothing otherwise).

#include "komorebi/scene/scene.hpp"

namespace kmr::scene {

/// True when the scene has a ground of its own. The test samples the x/z rectangle of
/// the scene's bounds (every mesh) at 64 x 64 points and, at each, finds the lowest
/// triangle of any mesh over it. A point is on the ground when that lowest triangle
/// belongs to a receiving mesh, is near-horizontal (|geometric normal . y| > 0.9), and is
/// joined to y = 0 by such points: it lies within 0.5 m of y = 0, or next to a ground
/// point whose height differs by at most 0.5 m + half the distance between the two (a
/// slope the normal test allows). So flat lawns at y = 0 and gentle hills rising from it
/// count; a canopy's leaf cards (the lowest surface under a lone crown, but metres up)
/// and small patches do not. The scene has its own ground when at least half the points
/// are on it. An empty scene, or one whose bounds have no x/z area, has none.
bool has_own_ground(const Scene& scene);

/// Appends a ground_plane (mesh "ground", receives and casts) at y = 0, the square
/// centred on the scene's x/z bounds that covers them grown by `margin` metres on every
/// side; 20 m by default, the shadow of a 10 m crown under a sun 27 degrees up. Its UVs
/// are world x, z in metres. InputError for an empty scene or a margin that is negative
/// or not finite.
void add_ground_plane(Scene& scene, float margin = 20.0f);

} // namespace kmr::scene
