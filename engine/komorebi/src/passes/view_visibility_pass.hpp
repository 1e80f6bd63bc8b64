#pragma once
// view_visibility: the screen-space sun-visibility mask. Reads the host's depth buffer and
// the cascade levels' maps, writes V per pixel (before n.L) and, on request, the world
// position each pixel centre sees. Each pixel runs shaders/common/komorebi_cascades.glsl,
// the per-position evaluator a forward shader can include too.
//
// The mask is R16_UNORM: V lies in [0, 1], and 16 bits keep a still scene's mask steady to
// 1.5e-5 (R8's 1/255 steps would band soft penumbrae and flicker as the camera moves), at
// half the bandwidth of R32F.

#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/results.hpp"
#include "komorebi/view.hpp"
#include "komorebi/vk/compute_kernel.hpp"
#include "komorebi/vk/resources.hpp"

#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr {

/// Clip (x, y, depth, 1) to positions relative to `origin` (homogeneous): what the passes
/// that read the host's depth buffer take it back to positions with.
glm::mat4 clip_to_local(const ViewTransform& view, glm::dvec3 origin);

class ViewVisibilityPass {
  public:
    static constexpr VkFormat kMaskFormat = kViewMaskFormat;
    /// World x, y, z; w = 0 sky, 1 + the pixel's level and blend on a surface (ViewFrame::positions).
    static constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

    ViewVisibilityPass(const vk::Context& ctx, double sun_radius_deg);

    /// The levels as komorebi_cascades.glsl reads them (its storage buffer), finest first,
    /// fixed once their light spaces are; `slabs` is left zero (slab_constants). Level k holds
    /// what lies within cascades[k].distance of `eye` (local coordinates), fading out over
    /// CascadeOptions::kBlendTexels of its ground texel before it.
    static std::vector<CascadeLevelGpu> shader_levels(std::span<const DappledFrame> levels,
                                                      std::span<const CascadeLevel> cascades, glm::dvec3 eye);
    /// CascadeLevelGpu::slabs of the finest level (only its height slabs are bound: the
    /// receivers nearest the camera, where a spot's size shows); zero without slab maps,
    /// which exist once the level's passes are declared.
    static glm::vec4 slab_constants(const DappledFrame& finest);
    /// The far field's entry of the storage buffer, after the levels': its light space, and
    /// uniform_visibility 1 where `far` is inactive (no far field: V = 1 past the levels).
    static CascadeLevelGpu far_level(const DappledFrame& far);
    /// Texels over which the far field fades to V = 1 at its window's edge.
    static constexpr float kFarFieldBlendTexels = 8.0f;
    /// tan of the sun's angular radius, the evaluator's tan_alpha.
    float tan_alpha() const { return tan_alpha_; }

    /// What the passes read of one level: its V, sun map and nearest depths (invalid for a
    /// level skipped with a uniform V), and level 0's height slab maps.
    struct LevelMaps {
        graph::ImageHandle visibility, sun_map, nearest;
    };
    struct Inputs {
        std::vector<LevelMaps> levels;             ///< finest first, at most kMaxLevels
        std::vector<graph::ImageHandle> slab_maps; ///< level 0's (read where gpu_levels[0].slabs.z > 0)
        graph::ImageHandle far_field;              ///< the far field's map; invalid without one
    };
    static Inputs inputs_of(std::span<const DappledFrame> levels, const DappledFrame& far);

    /// Adds "view_visibility": samples `depth` (any depth format, sampled usage) and each
    /// level's maps (`gpu_levels`: ViewFrame::levels_buffer of the same levels, the far
    /// field's entry last);
    /// writes `mask` (kMaskFormat) and, when
    /// valid, `positions` (kPositionFormat). `origin` is the levels' local origin (world);
    /// `frame_index` picks the slot of the levels' buffer; `surface_visibility` >= 0 gives
    /// every surface that V instead (the sun is down). Returns the written versions.
    struct Written {
        graph::ImageHandle mask, positions;
    };
    Written add(graph::RenderGraph& graph, const Inputs& maps, std::span<const CascadeLevelGpu> gpu_levels,
                graph::ImageHandle depth, const ViewTransform& view, glm::dvec3 origin, graph::ImageHandle mask,
                graph::ImageHandle positions, uint64_t frame_index, float surface_visibility = -1.0f);

  private:
    vk::ComputeKernel ground_, off_ground_; ///< view_visibility, view_visibility.off_ground
    vk::UniqueSampler linear_, nearest_;
    vk::Image dummy_;                                                ///< bound for levels without maps
    vk::Image no_positions_;                                         ///< bound for positions when they are not written
    std::array<vk::Buffer, kFramesInFlight * kMaxViewSlots> levels_; ///< by frame slot (DappledLight::declare_view)
    float tan_alpha_;
};

} // namespace kmr
