#pragma once
// Level of detail for surfaces (trunks, branches, anything opaque that is not a crown of
// cards): meshoptimizer simplifies the mesh to a quarter of its triangles per level, and
// reports how far the simplified surface strays from the original. A view draws a copy at
// the coarsest level whose error stays under a pixel at the copy's distance. Cards do not
// simplify like a surface (each is its own quad): casters/card_lods.hpp thins them instead.

#include "casters/card_lods.hpp"
#include "komorebi/scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace kmr {

/// One simplified level: indices into the mesh's own vertices, and its error in metres.
struct SurfaceLod {
    std::vector<uint32_t> indices;
    float error = 0.0f;
};

/// Levels 1 .. kCardLods - 1 of `mesh` (an instanced opaque surface of at least 256
/// triangles: a tree's trunk and branches, placed far and wide), level L simplified from the
/// mesh toward 4^-L of its triangles (meshopt_simplifySloppy: it may merge a tree's separate
/// branches, as the eye does within a pixel's error; the topology-keeping simplifier left
/// 3/4 of a branch skeleton's triangles), errors never falling with the level; empty for
/// anything else. A mesh placed once (a terrain, a
/// building) keeps full detail: simplifying the forest's flat ground left dark slabs where
/// its collapsed triangles met, 30 m from the eye.
std::vector<SurfaceLod> simplified_levels(const scene::Mesh& mesh, const scene::Material& material);

} // namespace kmr
