#pragma once
// A scene::Scene uploaded for drawing: one vertex buffer, one index buffer, one instance
// buffer, the base colour textures and a draw per mesh. A mesh placed once is stored in
// world space relative to a local origin (so that scenes far from the world origin keep
// fp32 precision) with one identity instance; an instanced mesh is stored once in its own
// space, its instances' translations relative to the origin.

#include "casters/card_lods.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/vk/resources.hpp"
#include "plan/scene_summary.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace kmr {

/// One interleaved vertex (shaders/passes/sun_map.vert and lighting.vert locations 0-4).
using GpuVertex = CasterVertexGpu;

/// `mesh`'s vertices as the vertex buffer holds them: a mesh placed once relative to `origin`,
/// an instanced one in its own space.
std::vector<GpuVertex> vertex_records(const scene::Mesh& mesh, glm::dvec3 origin);

/// One placement as shaders/common/caster_instance.glsl reads it (vertex binding 1, per
/// instance, locations 5-8); wind_phase is instance_wind_phase(), 0 for a mesh placed once.
using GpuInstance = InstanceGpu;

/// `at` as the instance buffer holds it, its translation relative to `origin`.
GpuInstance gpu_instance(const scene::Instance& at, glm::dvec3 origin);

/// A copy's wind phase in [0, 1) from its world translation, so that copies standing
/// anywhere in a forest do not sway in step (a Weyl mix of x and z, in double: the same
/// for a copy whatever the local origin).
float instance_wind_phase(glm::dvec3 world_translation);

/// Vertex bindings of every caster-drawing pipeline: 0 per vertex (GpuVertex), 1 per
/// instance (GpuInstance).
std::vector<VkVertexInputBindingDescription> caster_vertex_bindings();

/// Vertex inputs of the passes that draw casters: every GpuVertex attribute (the normal,
/// location 1, only `with_normal`: lighting needs it, the sun passes do not) and the
/// instance's rows.
std::vector<VkVertexInputAttributeDescription> caster_vertex_attributes(bool with_normal = false);

/// Material values a draw pushes (matches the `material` vec4 of the shaders).
struct GpuMaterial {
    float alpha_mode = 0; ///< 0 opaque, 1 mask, 2 blend
    float alpha_cutoff = 0.5f;
    float base_alpha = 1;
    float has_texture = 0;
    glm::vec4 base_color{1.0f};
};

/// One level of detail of a draw: its indices and where its vertices start.
struct GpuLod {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0;
};

/// One mesh's indices (per level of detail), instances and material.
struct GpuDraw {
    std::array<GpuLod, kCardLods> lods; ///< [0] the mesh itself; a card mesh's thinned levels after it
    uint32_t lod_count = 1;
    uint32_t first_instance = 0; ///< in GpuScene::instances(), or in host_instances
    uint32_t instance_count = 1;
    /// A host's own instance buffer this draw's copies come from (use_host_instances), bound
    /// at host_offset; VK_NULL_HANDLE: GpuScene::instances().
    VkBuffer host_instances = VK_NULL_HANDLE;
    VkDeviceSize host_offset = 0;
    /// A host's own vertex buffer this draw's vertices come from (use_host_vertices): its
    /// GpuVertex records from host_vertex_offset, lods[0] only; VK_NULL_HANDLE: GpuScene::vertices().
    VkBuffer host_vertices = VK_NULL_HANDLE;
    VkDeviceSize host_vertex_offset = 0;
    int32_t texture = -1; ///< index into GpuScene::textures, -1 = none
    GpuMaterial material;
    bool casts = true;
    bool receives = true;
    scene::Bounds bounds; ///< world bounds of every copy at rest
    bool moves = false;   ///< has wind data: may leave `bounds` by up to kWindReach
};

class GpuScene {
  public:
    /// Uploads `scene`. `origin` becomes the local origin (use the receivers' centre).
    GpuScene(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin);

    glm::dvec3 origin() const { return origin_; }
    const vk::Buffer& vertices() const { return vertices_; }
    const vk::Buffer& indices() const { return indices_; }
    const vk::Buffer& instances() const { return instances_; }
    const std::vector<GpuDraw>& draws() const { return draws_; }
    /// Every copy of every draw, for passes that draw them all (draw_casters).
    const std::vector<DrawRun>& all_draws() const { return all_draws_; }
    /// Replaces the copies of mesh `mesh` (its index in the uploaded scene::Scene) by
    /// `placements`, as many as it has: their part of the instance buffer is rewritten (in
    /// Morton order again) and the bounds the plan culls by follow. The caller waits for the
    /// frames that still draw the old ones. Throws kmr::InputError for a mesh out of range,
    /// one placed once (stored in world space) or another count.
    void set_instances(size_t mesh, std::span<const scene::Instance> placements);
    /// Draws mesh `mesh`'s copies from the host's `buffer` (GpuInstance records from `offset`,
    /// as many as `bounds`, each copy's world bounds at rest, which culling reads). Throws
    /// kmr::InputError for a mesh out of range or placed once, or a null buffer.
    void use_host_instances(size_t mesh, VkBuffer buffer, VkDeviceSize offset, std::span<const scene::Bounds> bounds);
    /// Draws mesh `mesh`'s vertices from the host's `buffer` (GpuVertex records from
    /// `offset`, as many as the mesh has), at full detail, its bounds widened by `reach`
    /// metres (how far the host's motion takes a vertex from its rest position). Throws
    /// kmr::InputError for a mesh out of range or without triangles, a null buffer or a
    /// negative reach.
    void use_host_vertices(size_t mesh, VkBuffer buffer, VkDeviceSize offset, float reach);
    /// Bytes of device memory its buffers and textures hold.
    VkDeviceSize device_bytes() const { return device_bytes_; }
    /// Texture views; white_texture() stands in for untextured draws.
    VkImageView texture_view(int32_t index) const;
    VkSampler sampler() const { return sampler_.get(); }
    /// Bounds of the casters in world space.
    const scene::Bounds& caster_bounds() const { return caster_bounds_; }
    bool empty() const { return draws_.empty(); }
    /// What a frame's plan reads of the casters (plan/scene_summary.hpp).
    const SceneSummary& summary() const { return summary_; }

  private:
    /// The draw of scene mesh `mesh` for `what` (throws kmr::InputError for one out of range or
    /// without triangles).
    size_t draw_of(size_t mesh, const std::string& what) const;
    /// The same, instanced (throws kmr::InputError otherwise).
    size_t instanced_draw(size_t mesh, const std::string& what) const;
    /// The casters' bounds and the summary's, after a draw's copies changed.
    void update_caster_bounds();

    const vk::Context& ctx_;
    glm::dvec3 origin_;
    scene::Bounds area_;                ///< the scene's bounds at upload (the Morton grid)
    std::vector<int32_t> draw_of_mesh_; ///< per scene mesh: its draw, -1 when it has no triangles
    std::vector<scene::Bounds> local_;  ///< per draw: the mesh's own bounds
    vk::Buffer vertices_;
    vk::Buffer indices_;
    vk::Buffer instances_;
    std::vector<vk::Image> textures_;
    vk::Image white_;
    vk::UniqueSampler sampler_;
    std::vector<GpuDraw> draws_;
    std::vector<DrawRun> all_draws_;
    VkDeviceSize device_bytes_ = 0;
    scene::Bounds caster_bounds_;
    SceneSummary summary_;
};

} // namespace kmr
