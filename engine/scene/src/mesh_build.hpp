#pragma once
// Small geometry builders shared by the procedural scenes. Internal to the scene module.

#include "komorebi/scene/scene.hpp"

#include <cstdint>
#include <string>

namespace kmr::scene::detail {

/// PCG32 (O'Neill): a fixed, portable stream so procedural scenes are identical on every
/// platform and standard library.
class Rng {
  public:
    explicit Rng(uint64_t seed) {
        next();
        state_ += seed;
        next();
    }
    uint32_t next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + 1442695040888963407ULL;
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
    }
    /// Uniform in [0, 1) with 24 bits.
    float unit() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }
    float uniform(float a, float b) { return a + (b - a) * unit(); }
    /// Uniform integer in [0, n).
    uint32_t below(uint32_t n) { return static_cast<uint32_t>((uint64_t(next()) * n) >> 32); }

  private:
    uint64_t state_ = 0;
};

/// Adds a material and returns its index.
uint32_t add_material(Scene& scene, Material material);

/// Adds an empty mesh with `material` and returns a reference to it.
Mesh& add_mesh(Scene& scene, const std::string& name, uint32_t material);

/// A flat opaque material of linear `color`.
Material flat_material(const std::string& name, glm::vec3 color);

/// Appends quad p0 p1 p2 p3 (counter-clockwise seen from the side `normal` points to)
/// as two triangles with its own four vertices and UVs (0,1) (1,1) (1,0) (0,0).
void add_quad(Mesh& mesh, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, glm::vec3 normal);

/// Appends a box with centre (local origin) transformed by `xf`, half extents `half`.
void add_box(Mesh& mesh, const glm::mat4& xf, glm::vec3 half);

/// Appends an open frustum (no caps) from a (radius ra) to b (radius rb) with `sides`
/// sides. Returns the index of its first vertex so callers can fill per-vertex data.
uint32_t add_frustum(Mesh& mesh, glm::vec3 a, glm::vec3 b, float ra, float rb, int sides);

/// Any unit vector perpendicular to `v` (unit).
glm::vec3 perpendicular(glm::vec3 v);

} // namespace kmr::scene::detail
