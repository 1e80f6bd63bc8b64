#include "terrain.hpp"

#include "komorebi/base/error.hpp"
#include "lawn.hpp"
#include "mesh_build.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr::scene::detail {

Terrain::Terrain(float side, float cell_size, float hill_height, uint32_t seed) {
    if (!(std::isfinite(side) && side > 0.0f))
        throw InputError("terrain side " + std::to_string(side) + " must be a positive number of metres");
    if (!(std::isfinite(cell_size) && cell_size > 0.0f))
        throw InputError("terrain cell_size " + std::to_string(cell_size) + " must be a positive number of metres");
    if (!(std::isfinite(hill_height) && hill_height >= 0.0f))
        throw InputError("terrain hill_height " + std::to_string(hill_height) + " must be >= 0 metres");
    const double cells = std::ceil(double(side) / double(cell_size) - 1e-6);
    if (cells > kMaxCellsPerSide)
        throw InputError("terrain of side " + std::to_string(side) + " m in cells of " + std::to_string(cell_size) +
                         " m needs " + std::to_string(int64_t(cells)) + " cells a side; at most " +
                         std::to_string(kMaxCellsPerSide) + " are allowed (use larger cells)");
    cells_ = std::max(1, int(cells));
    half_ = 0.5f * side;
    cell_ = side / float(cells_);
    heights_.assign(size_t(cells_ + 1) * size_t(cells_ + 1), 0.0f);
    if (hill_height == 0.0f) return;

    const int period = std::max(1, int(std::lround(side / kHillSpacing)));
    for (int j = 0; j <= cells_; ++j)
        for (int i = 0; i <= cells_; ++i) {
            const glm::vec2 p(float(i) / float(cells_), float(j) / float(cells_));
            heights_[size_t(j) * size_t(cells_ + 1) + size_t(i)] =
                0.7f * value_noise(p, period, seed) + 0.3f * value_noise(p, 2 * period, seed + 1u);
        }
    const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
    const float low = *lo, range = *hi - *lo;
    for (float& h : heights_)
        h = range > 0.0f ? hill_height * (h - low) / range : 0.0f;
}

float Terrain::height_at(float x, float z) const {
    const float gx = std::clamp((x + half_) / cell_, 0.0f, float(cells_));
    const float gz = std::clamp((z + half_) / cell_, 0.0f, float(cells_));
    const int i = std::min(int(gx), cells_ - 1), j = std::min(int(gz), cells_ - 1);
    const float u = gx - float(i), v = gz - float(j);
    // The mesh splits each cell along the diagonal from (i, j + 1) to (i + 1, j).
    if (u + v <= 1.0f)
        return height(i, j) + u * (height(i + 1, j) - height(i, j)) + v * (height(i, j + 1) - height(i, j));
    return height(i + 1, j + 1) + (1.0f - u) * (height(i, j + 1) - height(i + 1, j + 1)) +
           (1.0f - v) * (height(i + 1, j) - height(i + 1, j + 1));
}

Scene Terrain::mesh() const {
    Scene scene;
    Mesh& m = add_mesh(scene, "ground", add_material(scene, flat_material("ground", {0.22f, 0.20f, 0.15f})));
    const int n = cells_ + 1;
    m.positions.reserve(size_t(n) * n);
    m.normals.reserve(size_t(n) * n);
    m.uvs.reserve(size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = coordinate(i), z = coordinate(j);
            m.positions.emplace_back(x, height(i, j), z);
            m.uvs.emplace_back(x, z);
            // Central differences (one-sided at the edges): the normal of the height field.
            const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, cells_);
            const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, cells_);
            const float dx = (height(i1, j) - height(i0, j)) / (float(i1 - i0) * cell_);
            const float dz = (height(i, j1) - height(i, j0)) / (float(j1 - j0) * cell_);
            m.normals.push_back(glm::normalize(glm::vec3(-dx, 1.0f, -dz)));
        }
    m.indices.reserve(size_t(cells_) * cells_ * 6);
    for (int j = 0; j < cells_; ++j)
        for (int i = 0; i < cells_; ++i) {
            const auto v00 = uint32_t(j * n + i), v10 = v00 + 1, v01 = v00 + uint32_t(n), v11 = v01 + 1;
            // Counter-clockwise seen from +Y (z grows southward), split along v01-v10.
            m.indices.insert(m.indices.end(), {v01, v11, v10, v01, v10, v00});
        }
    return scene;
}

} // namespace kmr::scene::detail
