#pragma once
// How many levels of detail a caster mesh has, and which one a footprint asks for: the rule
// the culling applies per copy (frame_plan's visible_casters and visible_in_view). The levels
// themselves are built at upload (casters/card_lods.hpp, casters/surface_lods.hpp).

#include <cstdint>

namespace kmr {

/// Levels of a card chain (and of a simplified surface): 0 (every card) to kCardLods - 1
/// (one card in 64, 8 times as big).
inline constexpr uint32_t kCardLods = 4;

/// The coarsest level whose cards stay at most `texels_per_card` footprints wide when a
/// footprint (a texel, a pixel) is `footprint` metres and a full-detail card `side` metres.
uint32_t card_lod_for(float side, double footprint, double texels_per_card = 2.0);

} // namespace kmr
