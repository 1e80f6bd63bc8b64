#pragma once
// A scene::Scene uploaded for drawing: one vertex buffer, one index buffer, the base
// colour textures and a draw per mesh. Positions are stored relative to a local origin
// so that scenes far from the world origin keep fp32 precision.

#include "komorebi/scene/scene.hpp"
#include "komorebi/vk/resources.hpp"
#include "plan/scene_summary.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace kmr {

/// One interleaved vertex (shaders/passes/sun_map.vert and lighting.vert locations 0-4).
struct GpuVertex {
    glm::vec3 position; ///< relative to GpuScene::origin
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec3 pivot; ///< relative to GpuScene::origin
    glm::vec3 wind;  ///< branch weight, flutter weight, phase
};
static_assert(sizeof(GpuVertex) == 56);

/// Vertex inputs of the passes that draw casters (sun_map.vert and sun_layers): every
/// GpuVertex attribute but the normal (location 1), which only lighting needs.
std::vector<VkVertexInputAttributeDescription> caster_vertex_attributes();

/// Material values a draw pushes (matches the `material` vec4 of the shaders).
struct GpuMaterial {
    float alpha_mode = 0; ///< 0 opaque, 1 mask, 2 blend
    float alpha_cutoff = 0.5f;
    float base_alpha = 1;
    float has_texture = 0;
    glm::vec4 base_color{1.0f};
};

/// One mesh's indices and material.
struct GpuDraw {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0;
    int32_t texture = -1; ///< index into GpuScene::textures, -1 = none
    GpuMaterial material;
    bool casts = true;
    bool receives = true;
    scene::Bounds bounds; ///< world bounds of the mesh at rest
    bool moves = false;   ///< has wind data: may leave `bounds` by up to kWindReach
};

class GpuScene {
  public:
    /// Uploads `scene`. `origin` becomes the local origin (use the receivers' centre).
    GpuScene(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin);

    glm::dvec3 origin() const { return origin_; }
    const vk::Buffer& vertices() const { return vertices_; }
    const vk::Buffer& indices() const { return indices_; }
    const std::vector<GpuDraw>& draws() const { return draws_; }
    /// 0 .. draws().size() - 1: every draw, for passes that draw them all (draw_casters).
    const std::vector<uint32_t>& all_draws() const { return all_draws_; }
    /// Texture views; white_texture() stands in for untextured draws.
    VkImageView texture_view(int32_t index) const;
    VkSampler sampler() const { return sampler_.get(); }
    /// Bounds of the casters in world space.
    const scene::Bounds& caster_bounds() const { return caster_bounds_; }
    bool empty() const { return draws_.empty(); }
    /// What a frame's plan reads of the casters (plan/scene_summary.hpp).
    const SceneSummary& summary() const { return summary_; }

  private:
    glm::dvec3 origin_;
    vk::Buffer vertices_;
    vk::Buffer indices_;
    std::vector<vk::Image> textures_;
    vk::Image white_;
    vk::UniqueSampler sampler_;
    std::vector<GpuDraw> draws_;
    std::vector<uint32_t> all_draws_;
    scene::Bounds caster_bounds_;
    SceneSummary summary_;
};

} // namespace kmr
