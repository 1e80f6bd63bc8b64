#pragma once
// Level of detail for crowns of alpha-tested cards (single leaves or sprigs): where a sun
// map's texel or a view's pixel is much coarser than a card, drawing every card at full
// detail is wasted work. Level L keeps one card in 4^L, grown 2^L times about its centre:
// the kept cards cover the same total area, so the crown's expected transmittance along any
// ray (Beer-Lambert over the cards' area density) is that of the full crown, and the
// subsets are nested (what level 2 keeps, level 1 keeps), so a change of level moves few
// cards.

#include "komorebi/scene/scene.hpp"

#include <cstdint>
#include <optional>

namespace kmr {

/// Levels of a card chain: 0 (every card) to kCardLods - 1 (one card in 64, 8 times as big).
inline constexpr uint32_t kCardLods = 4;

/// The mean side of `mesh`'s cards (the square root of their mean area) when its triangles
/// are independent cards, each two triangles over four vertices of its own and the mesh
/// alpha-tested or blended; nothing otherwise (surfaces do not thin like this).
std::optional<float> card_side(const scene::Mesh& mesh, const scene::Material& material);

/// `mesh` (a card mesh: card_side has a value) at `level` >= 1: the kept cards with their
/// vertices (positions grown about the card's centre, the rest copied) and indices.
scene::Mesh thinned_cards(const scene::Mesh& mesh, uint32_t level);

/// The coarsest level whose cards stay at most `texels_per_card` footprints wide when a
/// footprint (a texel, a pixel) is `footprint` metres and a full-detail card `side` metres.
uint32_t card_lod_for(float side, double footprint, double texels_per_card = 2.0);

} // namespace kmr
