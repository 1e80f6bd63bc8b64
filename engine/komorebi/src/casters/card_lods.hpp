#pragma once
// Level of detail for crowns of alpha-tested cards (single leaves or sprigs): where a sun
// map's texel or a view's pixel is much coarser than a card, drawing every card at full
// detail is wasted work. Level L keeps one card in 4^L, grown about its centre so that the
// crown hides as much of the sky as it did: the subsets are nested (what level 2 keeps,
// level 1 keeps), so a change of level moves few cards.
//
// Growing the kept cards 2^L times keeps their total area, which keeps the transmittance of
// a crown of independently placed cards (Beer-Lambert over their area density), but real
// crowns are clumped: sprigs overlap their neighbours, and a thinned crown overlaps less, so
// it came out far darker (the mean T under a card-built oak's forest 0.06 for 0.14 at level
// 3). So each level's growth is calibrated per mesh (calibrated_growth): the one that gives
// the crown's covered area seen from above, alpha included, that full detail gives. How many
// levels there are and which one a footprint asks for is the plan's (plan/detail_levels.hpp).

#include "komorebi/scene/scene.hpp"
#include "plan/detail_levels.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace kmr {

/// The mean side of `mesh`'s cards (the square root of their mean area) when its triangles
/// are independent cards, each two triangles over four vertices of its own and the mesh
/// alpha-tested or blended; nothing otherwise (surfaces do not thin like this).
std::optional<float> card_side(const scene::Mesh& mesh, const scene::Material& material);

/// `mesh` (a card mesh: card_side has a value) at `level` >= 1: the kept cards with their
/// vertices (positions grown `grow` times about the card's centre, the rest copied) and indices.
scene::Mesh thinned_cards(const scene::Mesh& mesh, uint32_t level, float grow);

/// The area of the ground plane `mesh`'s cards hide from a sun straight above (the sum over a
/// grid of cells of 1 - T, metres^2; T the product of each card's 1 - opacity, from
/// `texture`'s alpha where it has one, as the sun pass tests it), grown `grow` times at `level`.
double covered_area(const scene::Mesh& mesh, const scene::Material& material, const scene::Texture* texture,
                    uint32_t level, float grow);

/// The growth of the cards kept at `level` that hides `full_area`, the area full detail
/// hides (covered_area at level 0), to 0.5 %; 2^level for a crown without clumping.
float calibrated_growth(const scene::Mesh& mesh, const scene::Material& material, const scene::Texture* texture,
                        uint32_t level, double full_area);

/// Every level's calibrated growth of `mesh`'s cards ([0] = 1). Remembered for the process
/// by the crown's content (its cards, material and texture), so uploading the same trees
/// again (set_casters, another module, a test's next scene) does not measure them again.
std::array<float, kCardLods> calibrated_growths(const scene::Mesh& mesh, const scene::Material& material,
                                                const scene::Texture* texture);

} // namespace kmr
