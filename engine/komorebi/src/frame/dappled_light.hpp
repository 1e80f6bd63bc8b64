#pragma once
// The dappled-light module as render-graph passes:
//
//   sun                (graphics) casters along L  -> sun map (sums, T) + nearest depth
//   kernel.sat_rows    (compute)  sun map          -> row prefix sums
//   kernel.sat_columns (compute)  row sums         -> summed-area table
//   kernel.<method>    (compute)  SAT (+ map)      -> visibility V in light space
//
// The kernel passes are the chosen method's (KMR_KERNEL_METHODS in settings.hpp lists them; each is one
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
//   casters outside the fitted light volume are not drawn (CPU culling per instance).
//
// On a view's level 0, receivers off the ground read height slab maps (sun.layers) wherever
// the casters' heights need them: layered draws its own; sat, separable and brute get the
// same raster for them alone (DappledFrame::off_ground names what each level evaluates).
//
// A view adds, past its last level, the far field (FarFieldPlan): far_field (graphics, T of
// every caster at its coarsest detail) and far_field.mean (compute, T averaged over blocks),
// run once and kept until the sun, the casters or the camera's neighbourhood change.

#include "casters/gpu_scene.hpp"
#include "frame/kept_levels.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/view.hpp"
#include "komorebi/vk/deferred_uploads.hpp"
#include "passes/far_field_pass.hpp"
#include "passes/ground_map_pass.hpp"
#include "passes/slab_raster_pass.hpp"
#include "passes/sun_kernel_pass.hpp"
#include "passes/sun_map_pass.hpp"
#include "passes/view_tiles_pass.hpp"
#include "passes/view_visibility_pass.hpp"
#include "plan/frame_plan.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kmr {

class SunKernelMethod; // engine/komorebi/src/methods/method.hpp

class DappledLight {
  public:
    /// `scene` must outlive this object; its origin is the light space's local origin.
    DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape);
    ~DappledLight();

    /// Plans one sun map fitted to settings.receivers (plan_sun_map) and declares its passes.
    /// Throws kmr::InputError for invalid settings (bad rectangle, elevation out of range).
    DappledFrame add_passes(graph::RenderGraph& graph, const DappledSettings& settings);

    /// The sun pass and the kernel of an active map's plan; with `view_tiles` (view_tiles'
    /// marks) the kernels compute only the tiles marked. Returns the frame with its handles.
    DappledFrame declare_map(graph::RenderGraph& graph, const LevelPlan& plan, graph::ImageHandle view_tiles = {});

    /// Adds a pass that resamples V onto the ground raster [rect] into `ground`
    /// (R32F storage). Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, DappledFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    /// Declares a view's plan (plan_view): each computed level's passes, the kept images of
    /// the reused ones (from `store`, which keeps the levels the plan keeps), view_tiles and
    /// view_visibility, which writes the mask over the depth buffer's extent. `frame_index`
    /// picks per-frame buffer slots: slot * kFramesInFlight + the slot's frame count, so
    /// that each camera's last kFramesInFlight frames have buffers of their own.
    ViewFrame declare_view(graph::RenderGraph& graph, const FramePlan& plan, const ViewRequest& view, VkExtent2D extent,
                           uint64_t frame_index, KeptLevels* store = nullptr);

    const sun::Shape& shape() const { return kernel_.shape(); }
    const GpuScene& scene() const { return scene_; }

  private:
    /// The far field of a view's plan (plan.far.needed): its passes into the image `store`
    /// keeps, or the kept image where the plan reuses it.
    DappledFrame declare_far_field(graph::RenderGraph& graph, const FarFieldPlan& plan, KeptLevels* store);

    /// A frame's first pass copies what was staged while it was built (uploads_): nothing is
    /// submitted or waited for during a frame.
    void add_pending_uploads(graph::RenderGraph& graph);

    const vk::Context& ctx_;
    const GpuScene& scene_;
    vk::DeferredUploads uploads_; ///< tables built during frames (methods, span tables)
    SunMapPass sun_pass_;
    SlabRasterPass slab_raster_; ///< level 0's height slabs where its method draws none
    SunKernelPass kernel_;       ///< what the methods share: SAT build, tiles, span tables
    GroundMapPass ground_pass_;
    FarFieldPass far_pass_;
    ViewVisibilityPass view_pass_;
    ViewTilesPass view_tiles_;
    /// The methods, by KernelMethod, each built on its first frame.
    std::vector<std::unique_ptr<SunKernelMethod>> methods_;
};

} // namespace kmr
