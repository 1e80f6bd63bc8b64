#pragma once
// CPU-side scene description shared by the GPU passes and the CPU reference.
// World units are metres, +Y up, ground plane y = 0, North = -Z, East = +X (glTF).
// No node hierarchy: a mesh placed once is stored in world space; a mesh placed many times
// (a forest's trees) is stored once in its own space with one Instance per placement.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace kmr::scene {

/// glTF alpha modes. OPAQUE casts fully; MASK casts where alpha >= cutoff; BLEND casts
/// with opacity alpha. Both faces of every triangle cast regardless of doubleSided.
enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

/// An RGBA8 texture in linear memory order (row 0 = first row of the file).
struct Texture {
    std::string name;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba; ///< width * height * 4 bytes
};

/// The subset of a glTF material that decides how a surface casts and is lit.
struct Material {
    std::string name;
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    glm::vec4 base_color_factor{1.0f};
    int32_t base_color_texture = -1; ///< index into Scene::textures, -1 if none
    bool double_sided = false;       ///< kept for shading; casting ignores it
};

/// Per-vertex wind data (see shaders/wind.glsl). Zero weights mean "does not move".
/// The procedural trees fill it so that a displacement proportional to the weights is
/// continuous across branch junctions: branch_weight is cumulative flexibility, 0 at the
/// trunk base, ~0.1 at the trunk top, rising along each branch level to 1 at twig tips;
/// a leaf's four corners carry the weight of its attachment point. flutter_weight is 0
/// at a leaf's petiole and 1 at its tip (0 on wood).
struct WindVertex {
    glm::vec3 pivot{0.0f}; ///< world-space point the vertex's branch bends around
    float branch_weight = 0.0f;
    float flutter_weight = 0.0f;
    float phase = 0.0f; ///< per-leaf phase in [0, 1)
};

/// Axis-aligned bounding box; empty when min > max.
struct Bounds {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    bool empty() const { return min.x > max.x; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Bounds& b) {
        if (!b.empty()) extend(b.min), extend(b.max);
    }
};

/// Where one copy of an instanced mesh stands: world = M * local for the affine M whose
/// three rows these are (row major 3x4, 48 bytes, the layout the GPU reads per instance).
struct Instance {
    glm::vec4 rows[3] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

    static Instance from_matrix(const glm::mat4& m);
    glm::mat4 matrix() const;
    glm::vec3 translation() const { return {rows[0].w, rows[1].w, rows[2].w}; }
    glm::vec3 apply(const glm::vec3& p) const {
        const glm::vec4 h(p, 1.0f);
        return {glm::dot(rows[0], h), glm::dot(rows[1], h), glm::dot(rows[2], h)};
    }
    /// The world bounds of `local` placed by this instance (its eight corners transformed).
    Bounds apply(const Bounds& local) const;
};
static_assert(sizeof(Instance) == 48);

/// A triangle list with one material: in world space, or in its own space with `instances`
/// placing copies of it.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; ///< empty, or one per position
    std::vector<glm::vec2> uvs;     ///< empty, or one per position
    std::vector<WindVertex> wind;   ///< empty, or one per position
    std::vector<uint32_t> indices;  ///< 3 per triangle
    uint32_t material = 0;          ///< index into Scene::materials
    bool casts = true;              ///< occludes the sun
    bool receives = true;           ///< is lit with dappled visibility
    /// Empty: the positions (and wind pivots) are world space, one copy. Otherwise they are
    /// the mesh's own space and each instance places a copy.
    std::vector<Instance> instances;

    /// Copies in the world: instances.size(), or 1.
    size_t copies() const { return instances.empty() ? 1 : instances.size(); }
    /// Bounds of the positions as stored (world space when not instanced).
    Bounds local_bounds() const;
    /// Bounds of every copy in world space.
    Bounds world_bounds() const;
};

/// A whole scene: meshes, their materials and textures. Materials and textures are
/// referenced by index; a mesh's material index is always valid.
struct Scene {
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;

    /// Bounds of every position of every casting mesh.
    Bounds caster_bounds() const;

    /// Bounds of every position of every mesh.
    Bounds bounds() const;

    /// Number of triangles over all meshes, each counted once per copy.
    size_t triangle_count() const;

    /// Every instance copied into a world-space mesh of its own: for consumers that need
    /// world triangles (tests, the CPU ground) on scenes small enough to afford them.
    Scene flattened() const;

    /// Moves `other`'s meshes, materials and textures into this scene, remapping the
    /// material and texture indices they use.
    void append(Scene other);
};

} // namespace kmr::scene
