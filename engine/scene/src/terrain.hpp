#pragma once
// A square height-field ground mesh for the forest scenes, and its height anywhere on it.
// Internal to the scene module.

#include "komorebi/scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace kmr::scene::detail {

/// A grid of square cells over |x|, |z| <= side / 2, each split into two triangles.
/// Hills are value noise about kHillSpacing apart, scaled to rise from y = 0 (the lowest
/// vertex) to hill_height; hill_height 0 gives a flat grid at exactly y = 0.
class Terrain {
  public:
    static constexpr float kHillSpacing = 35.0f;  ///< metres between hill tops, roughly
    static constexpr int kMaxCellsPerSide = 1024; ///< 2M triangles

    /// Whole cells of about `cell_size` fill the side. InputError for a non-positive or
    /// non-finite size, a negative hill height or more than kMaxCellsPerSide cells a side.
    Terrain(float side, float cell_size, float hill_height, uint32_t seed);

    /// The mesh's own height at (x, z), interpolated on the same triangle as the mesh
    /// (clamped to the square), so that things placed at it stand exactly on the mesh.
    float height_at(float x, float z) const;

    /// The grid as a Scene with one receiving, casting mesh "ground": shared vertices,
    /// normals from the height field, UVs in metres (u = x, v = z).
    Scene mesh() const;

  private:
    float height(int i, int j) const { return heights_[size_t(j) * size_t(cells_ + 1) + size_t(i)]; }
    float coordinate(int i) const { return -half_ + float(i) * cell_; }

    int cells_ = 1;
    float half_ = 0.0f;
    float cell_ = 0.0f;
    std::vector<float> heights_; ///< (cells_ + 1)^2, row j = z index
};

} // namespace kmr::scene::detail
