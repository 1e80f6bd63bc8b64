#pragma once
// The dappled-light module as render-graph passes:
//
//   sun                (graphics) casters along L  -> sun map (sums, T) + nearest depth
//   kernel.sat_rows    (compute)  sun map          -> row prefix sums
//   kernel.sat_columns (compute)  row sums         -> summed-area table
//   kernel.<method>    (compute)  SAT (+ map)      -> visibility V in light space
//
// The kernel passes are the chosen method's (kernel_method.hpp lists them; each is one
// file of engine/komorebi/src/methods/): separable runs kernel.separable_h and _v after
// the SAT, layered its own sun.layers raster and per-slab SATs, pcss reads the nearest
// depth only. `auto` is resolved per frame by kmr::choose_method (choose_method.hpp).
//
// Skipped when a scene does not need them (DappledFrame::skipped says why):
//   sun at or below the horizon, or fully eclipsed: no pass, V = 0;
//   no caster between the sun and the receivers:     no pass, V = 1;
//   every kernel under half a texel:                 sun + kernel.hard (V = T), no SAT;
//   sat and brute tiles whose footprint is all open or all opaque: kernel.tiles classifies
//     the 8 x 8 tiles through the SAT, the kernel writes V = 1 or 0 there and stops;
//   casters outside the fitted light volume are not drawn (CPU culling per mesh).


#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"
#include "frame/gpu_scene.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/view.hpp"
#include "passes/ground_map_pass.hpp"
#include "passes/sun_kernel_pass.hpp"
#include "passes/sun_map_pass.hpp"
#include "passes/view_tiles_pass.hpp"
#include "passes/view_visibility_pass.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kmr {

class SunKernelMethod; // engine/komorebi/src/methods/method.hpp
class LevelReuse;      // level_reuse.hpp

class DappledLight {
  public:
    /// `scene` must outlive this object; its origin is the light space's local origin.
    DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape);
    ~DappledLight();

    /// Fits the light space and adds this frame's passes to `graph`. Throws
    /// kmr::InputError for invalid settings (bad rectangle, elevation out of range).
    DappledFrame add_passes(graph::RenderGraph& graph, const DappledSettings& settings);

    /// Adds a pass that resamples V onto the ground raster [rect] into `ground`
    /// (R32F storage). Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, DappledFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    /// Fits the cascades to `view.camera`, adds each level's passes (as add_passes, with the
    /// level's receivers and texel) and view_visibility, which writes the mask over the
    /// depth buffer's extent. `frame_index` picks per-frame buffer slots. With `reuse`, a
    /// level it holds for the level's settings stands in for that level's passes, and each
    /// computed level is offered to it for later frames.
    ViewFrame add_view(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                       VkExtent2D extent, uint64_t frame_index, LevelReuse* reuse = nullptr);

    const sun::Shape& shape() const { return kernel_.shape(); }

  private:
    /// What a view's cascade level changes in add_passes.
    struct LevelLimits {
        bool allow_layered = true; ///< MethodQuery::allow_layered: off on a view's coarser levels
        /// The widest kernel in texels (LightSpaceRequest::max_kernel_radius): the kernel
        /// pass's limit, CascadeOptions::kMaxKernelTexels on a view's levels.
        double max_kernel_texels = SunKernelPass::kMaxRadius - 1; // the fractional blend reads r0 + 1
        uint32_t edge_texels = 0; ///< LightSpaceRequest::edge_texels: a view level's blend band
    };
    /// A frame's light space, method and casters, decided before any pass is declared.
    struct LevelPlan {
        DappledFrame frame;                    ///< no handles yet; active: declare_level() adds its passes
        std::vector<uint32_t> draws;           ///< the casters the sun pass draws
        KernelMethod run = KernelMethod::Auto; ///< the kernel that runs (hard where every kernel is tiny)
    };
    LevelPlan plan_level(const DappledSettings& settings, const LevelLimits& limits) const;
    /// The sun pass and the kernel of an active plan; with `view_tiles` (ViewTilesPass's
    /// marks) the kernels compute only the tiles marked.
    void declare_level(graph::RenderGraph& graph, const DappledSettings& settings, LevelPlan& plan,
                       graph::ImageHandle view_tiles);

    const vk::Context& ctx_;
    const GpuScene& scene_;
    SunMapPass sun_pass_;
    SunKernelPass kernel_; ///< what the methods share: SAT build, tiles, span tables
    GroundMapPass ground_pass_;
    ViewVisibilityPass view_pass_;
    ViewTilesPass view_tiles_;
    /// The methods, by KernelMethod, each built on its first frame.
    std::vector<std::unique_ptr<SunKernelMethod>> methods_;
};

} // namespace kmr
