#pragma once
// The dappled-light module as render-graph passes:
//
//   sun                (graphics) casters along L  -> sun map (sums, T) + nearest depth
//   kernel.sat_rows    (compute)  sun map          -> row prefix sums
//   kernel.sat_columns (compute)  row sums         -> summed-area table
//   kernel.<method>    (compute)  SAT (+ map)      -> visibility V in light space
//
// separable runs kernel.separable_h and kernel.separable_v after the SAT; layered adds its
// own sun.layers raster and per-slab SATs instead (separable_kernel.hpp, layered_kernel.hpp).
//
// Skipped when a scene does not need them (DappledFrame::skipped says why):
//   sun at or below the horizon, or fully eclipsed: no pass, V = 0;
//   no caster between the sun and the receivers:     no pass, V = 1;
//   every kernel under half a texel:                 sun + kernel.hard (V = T), no SAT;
//   sat and brute tiles whose footprint is all open or all opaque: kernel.tiles classifies
//     the 8 x 8 tiles through the SAT, the kernel writes V = 1 or 0 there and stops;
//   casters outside the fitted light volume are not drawn (CPU culling per mesh).

#include <memory>
#include <string>

#include "komorebi/gpu_scene.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/ground_map_pass.hpp"
#include "komorebi/layered_kernel.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/separable_kernel.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/sun_kernel_pass.hpp"
#include "komorebi/sun_map_pass.hpp"

namespace kmr {

/// Everything that decides one frame's dappled light. kmr::same_visibility_inputs
/// (frame_reuse.hpp) compares every field: add a new one there too.
struct DappledSettings {
    double sun_elevation_deg = 60.0;
    double sun_azimuth_deg = 180.0;
    KernelMethod method = KernelMethod::Auto;
    SeparableOptions separable;       ///< rank (0: from the error budget) for separable
    int layers = 4;                   ///< height slabs for layered, [1, 8]
    JointOptions joint;               ///< layered: the joint integral where 2+ slabs are partial
    GroundRect receivers;             ///< ground region whose visibility matters
    double ground_texel = 0.01;       ///< metres per ground sample wanted
    uint32_t sun_map_size = 0;        ///< 0: chosen from ground_texel and the sun
    uint32_t max_sun_map_size = 4096;
    WindGpu wind;                     ///< strength 0 = still
    /// Apply the skip rules above (except the sun-down one, which always applies), and
    /// kmr::Module's reuse of an unchanged frame. Off only to measure what they save and
    /// that they change nothing.
    bool skip_unneeded = true;
};

/// What a frame's passes produce, for the passes that consume it.
struct DappledFrame {
    bool active = false;             ///< false: no passes, V = uniform_visibility everywhere
    bool sun_up = false;             ///< above the horizon and not fully eclipsed
    float uniform_visibility = 0.0f; ///< V everywhere when !active (0: sun down, 1: no caster)
    std::string skipped;             ///< which skip rule applied, empty when none
    uint32_t casters_drawn = 0;      ///< meshes the sun pass draws
    uint32_t casters_culled = 0;     ///< casting meshes outside the light volume
    LightSpace ls;
    KernelMethod method = KernelMethod::Auto; ///< the method that ran (auto resolved)
    std::string method_reason;       ///< why auto chose it, plus the rank or slab count
    float sun_scale = 0.0f;          ///< eclipse dimming: visible share of the sun's light
    graph::ImageHandle sun_map;      ///< RGBA32F (sums, T)
    graph::ImageHandle nearest;      ///< RG32F nearest and farthest caster depth
    graph::ImageHandle visibility;   ///< R32F V in light space
    /// R32UI tile classes (SunKernelPass::TileClass) of sat and brute frames with
    /// skip_unneeded; invalid otherwise.
    graph::ImageHandle tiles;
};

class DappledLight {
public:
    /// `scene` must outlive this object; its origin is the light space's local origin.
    DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape);

    /// Fits the light space and adds this frame's passes to `graph`. Throws
    /// kmr::InputError for invalid settings (bad rectangle, elevation out of range).
    DappledFrame add_passes(graph::RenderGraph& graph, const DappledSettings& settings);

    /// Adds a pass that resamples V onto the ground raster [rect] into `ground`
    /// (R32F storage). Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, DappledFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    const sun::Shape& shape() const { return kernel_.shape(); }

private:
    /// What the SAT build of one sun map writes (sun_kernel_pass.hpp has the layouts).
    struct SatBuild {
        graph::ImageHandle row_sums, sat;
        graph::BufferHandle row_t, sat_t; ///< T's row sums and SAT alone, packed
    };
    /// The two SAT passes `rows_pass` and `columns_pass` on `sun_map`; their resources are
    /// named `resource` + "_rows", "_row_t", "", "_t", each followed by `tag`.
    SatBuild add_sat_build(graph::RenderGraph& graph, const LightSpace& ls, graph::ImageHandle sun_map,
                           const std::string& rows_pass, const std::string& columns_pass,
                           const std::string& resource, const std::string& tag);
    /// kernel.separable_h/_v from the SAT; returns V.
    graph::ImageHandle add_separable(graph::RenderGraph& graph, DappledFrame& frame, graph::ImageHandle sat,
                                     graph::ImageHandle row_sums, const DappledSettings& settings);
    /// sun.layers and per-slab sat kernels, combined; returns V.
    graph::ImageHandle add_layered(graph::RenderGraph& graph, DappledFrame& frame,
                                   const DappledSettings& settings);

    const vk::Context& ctx_;
    const GpuScene& scene_;
    SunMapPass sun_pass_;
    SunKernelPass kernel_;
    GroundMapPass ground_pass_;
    std::unique_ptr<SeparableKernelPass> separable_; ///< built on first use (one SVD)
    std::unique_ptr<LayeredKernelPass> layered_;     ///< built on first use
};

} // namespace kmr
