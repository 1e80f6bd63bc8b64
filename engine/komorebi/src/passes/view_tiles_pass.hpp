#pragma once
// view_tiles: which 8 x 8 tiles of each view level's V the view's pixels will read.
// A level's map covers the light footprint of the view's slice between the casters'
// heights (plus the kernels' reach and the blend band), but only ground pixels read V,
// and only where the finer levels leave them to that level: at eye level about half of
// level 0's map, less of the coarser ones'. One pass over the host's depth buffer marks
// every level (SunKernelPass::kTileMixed where read, kTileUnseen elsewhere); kernel.tiles
// and the kernels then leave the unseen tiles' V unwritten (shaders/passes/view_tiles.comp).

#include "komorebi/graph/graph.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/vk/compute_kernel.hpp"
#include "komorebi/vk/resources.hpp"
#include "passes/view_visibility_pass.hpp"
#include "plan/cascades.hpp"

#include <array>
#include <span>

namespace kmr {

struct DappledFrame; // komorebi/results.hpp

class ViewTilesPass {
  public:
    static constexpr size_t kLevels = CascadeOptions::kMaxLevels;
    using Marks = std::array<graph::ImageHandle, kLevels>;

    explicit ViewTilesPass(const vk::Context& ctx);

    /// Whether a level's kernel skips unseen tiles: those that read kernel.tiles' classes
    /// (sat, brute, layered); the others compute every texel whatever the marks.
    static bool kernel_reads_marks(KernelMethod run);

    /// What the marks come from: the host's depth buffer, how it maps to positions, the
    /// local origin and the frame's index (it picks the slot of the levels' buffer).
    struct View {
        graph::ImageHandle depth;
        ViewTransform transform;
        glm::dvec3 origin{0.0};
        uint64_t frame_index = 0;
    };
    /// Adds view_tiles over the levels whose light spaces are `levels` (this frame's, finest
    /// first; `gpu_levels`: the same as ViewVisibilityPass::shader_levels) when any is `marked`;
    /// returns each marked level's R32UI marks over SunKernelPass::tile_grid(its ls), invalid
    /// handles for the others.
    Marks add(graph::RenderGraph& graph, const View& view, std::span<const LightSpace> levels,
              std::span<const CascadeLevelGpu> gpu_levels, const std::array<bool, kLevels>& marked) const;

  private:
    vk::ComputeKernel kernel_;
    vk::UniqueSampler nearest_;
    vk::Image unmarked_; ///< 1x1, bound for levels not marked (never written)
    std::array<vk::Buffer, kFramesInFlight * kMaxViewSlots> levels_; ///< by frame slot (DappledLight::declare_view)
};

} // namespace kmr
