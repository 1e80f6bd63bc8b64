#pragma once
// Komorebi's integration API: the one header an engine includes.
//
//   kmr::vk::Context ctx(kmr::vk::HostVulkan{instance, physical, device, queue, family});
//   kmr::Module komorebi(ctx, casters, kmr::sun::ShapeDesc{});      // upload once
//   each frame:
//     kmr::DappledSettings s;  s.sun_elevation_deg = ...;  s.receivers = {...};
//     // a) inside the project's render graph:
//     kmr::Module::GraphFrame f = komorebi.add_to_graph(graph, s);  // sample f.visibility
//     // b) or into the host's own command buffer:
//     kmr::Module::RecordedFrame r = komorebi.record(cmd, s);       // sample r.view
//     // c) per pixel, for the host's camera and depth buffer (deferred lighting's mask):
//     kmr::ViewFrame v = komorebi.add_view_to_graph(graph, s, {camera, transform, depth}, extent);
//     // d) or per pixel into the host's own command buffer:
//     kmr::Module::RecordedView m = komorebi.record_view(cmd, s, {camera, transform, {}, depth});
//   receivers' shaders: #include "komorebi_visibility.glsl" and call
//     komorebi_ground_visibility(ls, visibility, position)  with ls = the frame's shader_constants.
//   A frame whose settings equal the last computed one's (still wind, same sun and
//   receivers) records nothing and hands out the kept visibility (Lighting::reused); call
//   set_casters() or invalidate() when the casters change.
//
// GLSL includes: shaders/common in the source tree; ${KOMOREBI_GLSL_DIR} after
// find_package(komorebi). docs/integration.md has the frame's passes and their costs.

#include "komorebi/dappled_light.hpp"
#include "komorebi/frame_reuse.hpp"
#include "komorebi/gpu_scene.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/level_reuse.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/version.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"

#include <array>
#include <glm/glm.hpp>
#include <memory>
#include <vulkan/vulkan.h>

namespace kmr {

/// "0.1.0": the version this library was built as (KOMOREBI_VERSION_STRING).
const char* version_string();

/// The dappled-light module for one set of casters and one sun shape.
class Module {
  public:
    /// Frames the host may have in flight when it uses record(): the output image of a
    /// frame is reused this many frames later.
    static constexpr uint32_t kFramesInFlight = 3;

    /// Uploads `casters` (positions relative to `local_origin`, which should lie near the
    /// receivers; y is ignored) and validates `shape`. Throws kmr::InputError for a bad
    /// shape or scene.
    Module(const vk::Context& ctx, const scene::Scene& casters, const sun::ShapeDesc& shape,
           glm::dvec3 local_origin = glm::dvec3(0.0));
    ~Module();
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    /// What a frame gives a receiver's shader.
    struct Lighting {
        bool sun_up = false; ///< false: V = 0 everywhere (sun down or fully eclipsed)
        /// True when V lives in the visibility image; false when the frame was skipped and
        /// V = uniform_visibility everywhere (0 sun down, 1 no caster in the way).
        bool mapped = false;
        /// True when nothing changed since the last computed frame: V is that frame's,
        /// bit for bit, and the module recorded no pass (no GPU work).
        bool reused = false;
        float uniform_visibility = 0.0f;
        float sun_scale = 0.0f; ///< multiply the sun's irradiance by this (eclipse dimming)
        glm::dvec3 sun_direction{0, 1, 0};
        LightSpace light_space;           ///< the sun map's frame (CPU, double)
        LightSpaceGpu shader_constants{}; ///< what komorebi_visibility.glsl's functions take
        /// World position -> (u, v, depth, 1): u, v in [0, 1] over the visibility image,
        /// depth in metres along L above the map's near plane.
        glm::dmat4 world_to_light{1.0};
    };

    /// The passes added to the caller's graph; `visibility` is R32F in light space, an
    /// image the module owns and keeps (kernel.export copies V into it) and leaves in
    /// SHADER_READ_ONLY_OPTIMAL: declare b.sample(frame.visibility, ...) to read it. A reused
    /// frame adds no pass and `visibility` is the kept image as the last frame left it.
    struct GraphFrame : Lighting {
        graph::ImageHandle visibility; ///< invalid when !mapped
        DappledFrame passes;           ///< every handle the module's passes produced (none when reused)
    };
    GraphFrame add_to_graph(graph::RenderGraph& graph, const DappledSettings& settings);

    /// Records this frame's passes into the host's `cmd` (recording, outside any
    /// rendering). The visibility lands in an image the module owns, in
    /// SHADER_READ_ONLY_OPTIMAL and visible to fragment and compute shaders that run after
    /// these commands; it holds uniform_visibility everywhere when the frame was skipped.
    struct RecordedFrame : Lighting {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        VkExtent2D extent{};
    };
    RecordedFrame record(VkCommandBuffer cmd, const DappledSettings& settings);

    /// Per-pixel visibility for the host's view, in the caller's graph: the cascades fitted
    /// to view.camera (view.cascades), each level's passes and view_visibility over
    /// view.depth (the host's depth buffer of `extent` pixels, reversed Z or not as
    /// view.transform says). Sample the returned mask (ViewVisibilityPass::kMaskFormat, V
    /// before n.L; 1 where the depth is the far plane) and multiply the sun's irradiance by
    /// it and by sun_scale. settings.receivers is not used: the view decides what receives.
    /// With still wind, a level whose window did not move since the frame that computed it
    /// runs no pass: its kept map and V are sampled (ViewFrame::levels_reused, LevelReuse).
    ViewFrame add_view_to_graph(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                                VkExtent2D extent);

    /// The host's depth buffer for record_view(), as the host's commands before it left it.
    struct HostDepth {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE; ///< of the depth aspect
        VkFormat format = VK_FORMAT_D32_SFLOAT;
        VkImageUsageFlags usage = 0; ///< what the image was created with (SAMPLED among them)
        VkExtent2D extent{};
        /// Its last use (say, late fragment tests writing it in ATTACHMENT_OPTIMAL): the
        /// module's first barrier waits for it, and its last one returns the image to this
        /// layout, visible to the stages and accesses named here.
        graph::ResourceState state;
    };
    /// What record_view() needs of the host's view.
    struct HostView {
        Camera camera;
        ViewTransform transform; ///< how `depth` maps back to world positions
        CascadeOptions cascades;
        HostDepth depth;
    };
    /// The mask record_view() leaves: R16_UNORM (ViewVisibilityPass::kMaskFormat) of the
    /// depth's extent, an image the module owns (one of kFramesInFlight), in
    /// SHADER_READ_ONLY_OPTIMAL and visible to fragment and compute shaders after the commands.
    struct RecordedView {
        bool sun_up = false;
        float sun_scale = 0.0f;
        glm::dvec3 sun_direction{0, 1, 0};
        uint32_t levels = 0, levels_reused = 0; ///< cascade levels, and those whose kept maps served
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        VkExtent2D extent{};
    };
    /// add_view_to_graph for a host without the render graph: records the cascade levels'
    /// passes and view_visibility into `cmd` (recording, outside any rendering).
    RecordedView record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view);

    /// Resamples `frame`'s light-space V onto the ground raster `rect` (the --visibility-out
    /// contract: pixel (i, j) centred at x0 + (i + 1/2)(x1 - x0)/W, row 0 north) into `ground`
    /// (R32F storage). Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, const GraphFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    /// Replaces the sun's shape (an eclipse starting, a new sun image). Waits for the queue
    /// first, as set_casters does. Throws kmr::InputError for a bad shape.
    void set_shape(const sun::ShapeDesc& shape);

    /// Replaces the casters (the next frame recomputes V). Waits for the queue first: frames
    /// in flight may still draw the old ones.
    void set_casters(const scene::Scene& casters);
    /// Forgets the kept visibility, so the next frame recomputes it even if nothing changed.
    void invalidate() {
        reuse_.forget();
        level_reuse_.forget();
    }

    /// GPU time of record()'s passes, a few frames late (see graph::Executor::timings).
    const graph::FrameTimings& timings() { return executor_.timings(); }
    const GpuScene& scene() const { return *scene_; }
    const sun::Shape& shape() const { return shape_; }

  private:
    /// What the last computed frame left for reuse: which path made it, its lighting and
    /// frame description, and the output image holding its V.
    enum class Path { Graph, Record };
    struct Kept {
        Path path = Path::Graph;
        Lighting lighting;
        DappledFrame frame;
        uint32_t output = 0; ///< index into outputs_
    };

    Lighting lighting_of(const DappledFrame& frame) const;
    /// The kept frame when `settings` may reuse it on `path`, else null.
    const Kept* reusable(Path path, const DappledSettings& settings) const;
    /// Imports the next output image and adds kernel.export, which copies the frame's V into
    /// it (or clears it to the uniform V of a skipped frame); returns the written version.
    graph::ImageHandle add_export(graph::RenderGraph& graph, const DappledFrame& frame, uint32_t output);
    /// Imports a kept output image as the last frame left it (no pass touches it).
    graph::ImageHandle import_kept(graph::RenderGraph& graph, uint32_t output) const;
    /// Remembers the frame just declared for reuse (or forgets, for a skipped frame).
    void keep(Path path, const DappledSettings& settings, const Lighting& lighting, const DappledFrame& frame,
              uint32_t output);

    const vk::Context& ctx_;
    sun::Shape shape_;
    glm::dvec3 origin_;
    std::unique_ptr<GpuScene> scene_;
    std::unique_ptr<DappledLight> dappled_;
    graph::Executor executor_;      ///< record()'s graphs
    graph::Executor view_executor_; ///< record_view()'s (each executor runs once a frame)
    /// V of the last frames, used in turn: a frame's image is rewritten kFramesInFlight
    /// computed frames later (reused frames do not advance the turn).
    std::array<vk::Image, kFramesInFlight> outputs_;
    std::array<vk::Image, kFramesInFlight> view_masks_; ///< record_view()'s masks, in turn
    uint64_t frame_ = 0;
    uint64_t view_frame_ = 0; ///< per-frame slots of add_view_to_graph
    FrameReuse reuse_;
    Kept kept_;
    LevelReuse level_reuse_; ///< add_view_to_graph's still levels
};

} // namespace kmr
