#pragma once
// Wind data for trees that arrive without it. Trees exported by other tools carry no
// WindVertex data (the module's own _WIND_PIVOT / _WIND_PARAMS attributes are Komorebi's),
// so they would stand still in any wind. derive_wind gives them the data wind.glsl reads,
// from their shape alone.

#include "komorebi/scene/scene.hpp"

#include <string>
#include <vector>

namespace kmr::scene {

/// Fills WindVertex data for the trees in `scene` whose meshes carry none, and returns how
/// many trees it derived. A tree is foliage (a casting mesh with an alpha MASK or BLEND
/// material) with the opaque casting meshes that stand in its footprint and reach its
/// crown (its wood); world-space foliage meshes whose footprints overlap are one tree,
/// instanced meshes placed by the same instances are one tree in their own space. Per tree:
///   - the trunk axis is vertical through the middle of the wood's lowest vertices (the
///     foliage's footprint centre without wood), its base at the wood's foot (y = 0 or
///     below without wood); every wood vertex bends around the base;
///   - branch weight grows with height and distance from the axis, 0 at the base and 1 at
///     the crown's outer top: 0.1 (h/H)^2 + 0.9 (r/R) sqrt(h/H), clamped to [0, 1];
///   - each card (a connected piece of foliage, vertices welded at 1 mm, no wider than
///     max(1.5 m, 0.15 H)) moves rigidly with the weight of its attachment point, the
///     vertex nearest the axis; its flutter weight is 0 there and 1 at its farthest
///     vertex; its phase is its own (a hash of its index), and each copy of an instanced
///     tree adds its own through the shader's per-instance phase;
///   - foliage pieces wider than that (one welded crown mesh) get per-vertex weights and
///     no flutter.
/// Meshes that already carry wind data, meshes that do not cast, flat meshes, opaque
/// meshes outside any tree's crown and foliage of fewer than 8 separate pieces (a fence,
/// a grille, a decal) are left alone. A world-space group wider than three
/// times its height (many trees in one mesh) is left still. Each derived or skipped tree
/// is named in `notes` when it is not null.
size_t derive_wind(Scene& scene, std::vector<std::string>* notes = nullptr);

} // namespace kmr::scene
