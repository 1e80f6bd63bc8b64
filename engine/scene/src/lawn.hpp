#pragma once
// The lawn the garden and the forests stand on, and the value noise it is drawn from.
// Internal to the scene module.

#include "komorebi/scene/scene.hpp"

#include <cstddef>
#include <cstdint>

namespace kmr::scene::detail {

/// Periodic value noise in [0, 1] on a `period`-cell lattice over the unit square,
/// smoothstep-blended (so it is continuous with a continuous slope).
float value_noise(glm::vec2 p, int period, uint32_t seed);

/// Metres of ground one copy of the lawn texture covers.
constexpr float kGroundTile = 16.0f;

/// A tileable `size` x `size` lawn (linear albedo): grass, drier grass and bare soil.
Texture lawn_texture(uint32_t size);

/// Turns mesh `mesh_index` of `scene`, whose UVs are in metres, into lawn: adds the
/// lawn texture, makes its material the textured "lawn" and scales its UVs to tiles.
void cover_with_lawn(Scene& scene, size_t mesh_index);

} // namespace kmr::scene::detail
