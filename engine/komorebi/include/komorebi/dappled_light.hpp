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

#include "komorebi/camera.hpp"
#include "komorebi/cascades.hpp"
#include "komorebi/gpu_scene.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/ground_map_pass.hpp"
#include "komorebi/kernel_method.hpp"
#include "komorebi/kernel_options.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/sun_kernel_pass.hpp"
#include "komorebi/sun_map_pass.hpp"
#include "komorebi/view_tiles_pass.hpp"
#include "komorebi/view_visibility_pass.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kmr {

class SunKernelMethod; // engine/komorebi/src/methods/method.hpp
class LevelReuse;      // level_reuse.hpp

/// Everything that decides one frame's dappled light. kmr::same_visibility_inputs
/// (frame_reuse.hpp) compares every field: add a new one there too.
struct DappledSettings {
    double sun_elevation_deg = 60.0;
    double sun_azimuth_deg = 180.0;
    KernelMethod method = KernelMethod::Auto;
    SeparableOptions separable; ///< rank (0: from the error budget) for separable
    int layers = 4;             ///< height slabs for layered, [1, 8]
    JointOptions joint;         ///< layered: the joint integral where 2+ slabs are partial
    PcssOptions pcss;           ///< tap counts of the pcss baseline
    GroundRect receivers;       ///< ground region whose visibility matters
    double ground_texel = 0.01; ///< metres per ground sample wanted
    uint32_t sun_map_size = 0;  ///< 0: chosen from ground_texel and the sun
    uint32_t max_sun_map_size = 4096;
    WindGpu wind; ///< strength 0 = still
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
    std::string method_reason;                ///< why auto chose it, plus the rank or slab count
    float sun_scale = 0.0f;                   ///< eclipse dimming: visible share of the sun's light
    graph::ImageHandle sun_map;               ///< RGBA32F (sums, T)
    graph::ImageHandle nearest;               ///< RG32F nearest and farthest caster depth
    graph::ImageHandle visibility;            ///< R32F V in light space
    /// R32UI tile classes (SunKernelPass::TileClass) of sat and brute frames with
    /// skip_unneeded; invalid otherwise.
    graph::ImageHandle tiles;
    /// A view level's marks of the tiles its pixels read (ViewTilesPass): the kernels write V
    /// there only. Invalid: V is written everywhere (the ground map, a level kept for later
    /// frames, which may read other tiles).
    graph::ImageHandle view_tiles;
    /// layered with 2+ slabs: each height slab's map (sun.layers, the sun map's format) and
    /// their plan. Off-ground receivers read them (komorebi_cascades.glsl): each slab above
    /// the receiver's height gets its own distance. Empty for the other methods.
    std::vector<graph::ImageHandle> slab_maps;
    SlabPlan slab_plan;
};

/// A view to light per pixel: the host's camera and depth buffer.
struct ViewRequest {
    Camera camera;
    ViewTransform transform;      ///< how the depth buffer maps back to world positions
    graph::ImageHandle depth;     ///< the host's depth buffer, sampled by view_visibility
    CascadeOptions cascades;      ///< how many levels, how far
    bool write_positions = false; ///< also write each pixel's world position (ViewFrame::positions)
};

/// A per-pixel frame: the cascade levels' passes and the screen-space mask.
struct ViewFrame {
    bool sun_up = false;
    float sun_scale = 0.0f; ///< eclipse dimming: multiply the sun's irradiance by it
    glm::dvec3 sun_direction{0, 1, 0};
    std::vector<CascadeLevel> plan;   ///< what each level was fitted to
    std::vector<DappledFrame> levels; ///< each level's passes (finest first)
    uint32_t levels_reused = 0;       ///< levels whose kept images stood in for their passes (LevelReuse)
    graph::ImageHandle mask;          ///< ViewVisibilityPass::kMaskFormat, V per pixel before n.L
    graph::ImageHandle positions;     ///< ViewVisibilityPass::kPositionFormat, with write_positions
    /// For a forward shader's komorebi_cascades.glsl: its storage buffer's contents (one per
    /// level of `levels`, whose visibility, sun_map and nearest images it samples) and tan_alpha.
    std::vector<CascadeLevelGpu> shader_levels;
    float tan_alpha = 0.0f;
};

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
