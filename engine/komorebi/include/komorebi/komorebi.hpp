#pragma once
// Komorebi's integration API: the one header an engine includes.
//
//   kmr::Module komorebi(kmr::vk::HostVulkan{instance, physical, device, queue, family, &device_info},
//                        casters, kmr::sun::ShapeDesc{});                 // upload once
//   each frame, one of the four paths docs/integration.md names (a) to (d):
//     kmr::DappledSettings s;  s.sun_elevation_deg = ...;  s.wind = kmr::make_wind_gpu(...);
//     // (a), (b) one sun map fitted to a ground rectangle, in the graph or the host's command buffer:
//     kmr::Module::GraphFrame f = komorebi.add_to_graph(graph, s);    // sample f.visibility
//     kmr::Module::RecordedFrame r = komorebi.record(cmd, s);         // sample r.view
//     // (c) per pixel, for the host's camera and depth buffer, in the graph (deferred lighting's mask):
//     kmr::ViewFrame v = komorebi.add_view_to_graph(graph, s, {{camera, transform}, depth}, extent);
//     // (d) per pixel into the host's own command buffer:
//     kmr::Module::RecordedView m = komorebi.record_view(cmd, s, {{camera, transform}, {depth...}});
//   Record calls (add_to_graph, record, add_view_to_graph, record_view) submit and wait for
//   nothing: what a frame needs anew is copied by its first pass. The constructor and the
//   set_* calls use the host's queue and wait (docs/integration.md, "Threads and the queue").
//   receivers' shaders: #include "komorebi_visibility.glsl" (one sun map) or
//     "komorebi_cascades.glsl" (a view's levels) from ${KOMOREBI_GLSL_DIR}.
//   A frame whose settings equal the last computed one's (still wind, same sun and
//   receivers) records nothing and hands out the kept visibility (Lighting::reused); call
//   set_casters() or invalidate() when the casters change.
//
// docs/integration.md has the frame's passes and their costs; docs/design.md how they work.

#include "komorebi/graph/handles.hpp"
#include "komorebi/graph/resources.hpp"
#include "komorebi/graph/timings.hpp"
#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/version.hpp"
#include "komorebi/view.hpp"
#include "komorebi/vk/host_vulkan.hpp"

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr {

namespace vk {
class Context;
}
namespace graph {
class RenderGraph;
} // namespace graph
namespace scene {
struct Scene;
struct Mesh;
struct Instance;
struct Bounds;
} // namespace scene

/// "0.1.0": the version this library was built as (KOMOREBI_VERSION_STRING).
const char* version_string();

/// The view mask's format: V per pixel before n.L. 16 bits keep a still scene's mask steady
/// to 1.5e-5 (R8's steps would band soft penumbrae) at half the bandwidth of R32F.
inline constexpr VkFormat kViewMaskFormat = VK_FORMAT_R16_UNORM;

/// The dappled-light module for one set of casters and one sun shape.
class Module {
  public:
    /// Frames the host may have in flight: the output images of a frame are reused this
    /// many frames later.
    static constexpr uint32_t kFramesInFlight = kmr::kFramesInFlight;

    /// Uploads `casters` and validates `shape`, on the host's device. The host must have
    /// created it with Vulkan 1.3, required_device_extensions() and the features
    /// enable_required_features() sets, and hands its create info in host.device_info.
    /// `local_origin` is a world point near the receivers (y is ignored): the module stores
    /// positions relative to it on the GPU so fp32 keeps millimetres kilometres from the
    /// world's origin; the casters stay in world coordinates, the module subtracts it. Throws
    /// kmr::InputError for a bad shape or scene, kmr::RuntimeError naming each feature or
    /// extension the host's device was created without, or what the physical device lacks.
    Module(const vk::HostVulkan& host, const scene::Scene& casters, const sun::ShapeDesc& shape,
           glm::dvec3 local_origin = glm::dvec3(0.0));
    /// The same on a vk::Context (the module's own device, or one made from a HostVulkan);
    /// `ctx` must outlive the module.
    Module(const vk::Context& ctx, const scene::Scene& casters, const sun::ShapeDesc& shape,
           glm::dvec3 local_origin = glm::dvec3(0.0));
    ~Module();
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    /// Device extensions the module needs (VK_KHR_push_descriptor).
    static std::vector<const char*> required_device_extensions();
    /// Sets the features the module needs in a host's feature chain before vkCreateDevice:
    /// dynamicRendering, synchronization2, maintenance4 (1.3), hostQueryReset (1.2),
    /// independentBlend, shaderStorageImageExtendedFormats (1.0).
    static void enable_required_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                                         VkPhysicalDeviceVulkan13Features& f13);

    /// What a frame gives a receiver's shader.
    struct Lighting {
        SunState sun; ///< !sun.up: V = 0 everywhere (sun down or fully eclipsed)
        /// True when V lives in the visibility image; false when the frame was skipped and
        /// V = uniform_visibility everywhere (0 sun down, 1 no caster in the way).
        bool mapped = false;
        /// True when nothing changed since the last computed frame: V is that frame's,
        /// bit for bit, and the module recorded no pass (no GPU work).
        bool reused = false;
        float uniform_visibility = 0.0f;
        LightSpace light_space;           ///< the sun map's frame (CPU, double)
        LightSpaceGpu shader_constants{}; ///< what komorebi_visibility.glsl's functions take
        /// World position -> (u, v, depth, 1): u, v in [0, 1] over the visibility image,
        /// depth in metres along L above the map's near plane.
        glm::dmat4 world_to_light{1.0};
    };

    /// The passes added to the caller's graph; `visibility` is R32F in light space, an
    /// image the module owns and keeps (visibility.export copies V into it) and leaves in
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
    /// view.transform says). Sample the returned mask (kViewMaskFormat, V before n.L; 1
    /// where the depth is the far plane) and multiply the sun's irradiance by it and by
    /// sun.scale. settings.receivers is not used: the view decides what receives. With
    /// still wind, a level whose window did not move since the frame that computed it runs
    /// no pass: its kept map and V are sampled (ViewFrame::levels_reused).
    ViewFrame add_view_to_graph(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                                VkExtent2D extent);

    /// The host's depth buffer for record_view(): how the host's commands left it, and how
    /// its commands after record_view() want it back.
    struct HostDepth {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE; ///< of the depth aspect
        VkFormat format = VK_FORMAT_D32_SFLOAT;
        VkImageUsageFlags usage = 0; ///< what the image was created with (SAMPLED among them)
        VkExtent2D extent{};
        /// Its last use before record_view() (say, late fragment tests writing it in
        /// DEPTH_ATTACHMENT_OPTIMAL): the module's first barrier waits for it.
        graph::ResourceState as_left;
        /// Its next use after record_view() (say, a lit pass testing against it read-only:
        /// early and late fragment tests, DEPTH_STENCIL_ATTACHMENT_READ, DEPTH_READ_ONLY_OPTIMAL):
        /// the module's last barrier takes the image to this layout, visible to these stages
        /// and accesses. Unset: as_left.
        std::optional<graph::ResourceState> wanted_back;
    };
    /// What record_view() needs of the host's view: the view and its depth buffer.
    struct HostView : View {
        HostDepth depth;
    };
    /// What one cascade level of a recorded view ran.
    struct LevelReport {
        KernelMethod method = KernelMethod::Auto; ///< the method that ran (kernel_method_name names it)
        std::string method_reason;                ///< why auto chose it
        std::string off_ground;                   ///< how receivers off the ground were evaluated
        bool reused = false;                      ///< its kept maps served: none of its passes ran
        LevelTexels texels;                       ///< sun-map texels rendered, filtered or kept
    };
    /// The mask record_view() leaves: kViewMaskFormat of the depth's extent, in an image the
    /// module owns (one of kFramesInFlight, rewritten that many record_view() calls later) in
    /// SHADER_READ_ONLY_OPTIMAL and visible to fragment and compute shaders after the
    /// commands, or in the host's own (HostMask) as it asked.
    struct RecordedView {
        SunState sun;
        uint32_t levels = 0, levels_reused = 0; ///< cascade levels, and those whose kept maps served
        std::vector<LevelReport> level_reports; ///< per level, finest first
        /// GPU time per pass of the latest recorded view the GPU has finished (a few frames
        /// late; frame 0: none yet), by timestamps. lavapipe's timestamps miss compute
        /// dispatches: time those by the clock (the profile's --clock-passes).
        graph::FrameTimings timings;
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        VkExtent2D extent{};
    };
    /// add_view_to_graph for a host without the render graph: records the cascade levels'
    /// passes and view_visibility into `cmd` (recording, outside any rendering).
    RecordedView record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view);

    /// A mask image the host owns, for record_view() to write: one per view and frame in
    /// flight, known before any frame is recorded, as many views a frame as the host likes
    /// (split screen, a probe, an editor). kViewMaskFormat, the depth's extent, TRANSFER_DST
    /// among its usage (the mask is copied into it whole).
    struct HostMask {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE; ///< handed back in RecordedView
        /// Its last use before record_view() (say, the previous frame's lit pass sampling it);
        /// the layout may be UNDEFINED (it is overwritten whole).
        graph::ResourceState as_left;
        /// Its next use (say, the lit pass sampling it: FRAGMENT_SHADER, SHADER_SAMPLED_READ,
        /// SHADER_READ_ONLY_OPTIMAL): the module's last barrier takes it there.
        graph::ResourceState wanted_back;
    };
    /// record_view() writing the mask into `mask`. Throws kmr::InputError for a null image or
    /// view, or wanted_back.layout UNDEFINED.
    RecordedView record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view,
                             const HostMask& mask);

    /// Resamples `frame`'s light-space V onto the ground raster `rect` (pixel (i, j)
    /// centred at x0 + (i + 1/2)(x1 - x0)/W, row 0 north) into `ground` (R32F storage).
    /// Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, const GraphFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    /// Replaces the sun's shape (an eclipse starting, a new sun image). Waits for the queue
    /// first, as set_casters does. Throws kmr::InputError for a bad shape.
    void set_shape(const sun::ShapeDesc& shape);
    /// Replaces the casters (the next frame recomputes V). Waits for the queue first: frames
    /// in flight may still draw the old ones.
    void set_casters(const scene::Scene& casters);
    /// Moves the copies of the casters' mesh `mesh` (its index in the scene::Scene handed to
    /// the module) to `placements`, as many as it has, without uploading the mesh again (a
    /// forest's trees replanted, an engine's own instance list). Waits for the queue first and
    /// recomputes V. Throws kmr::InputError for a mesh out of range, one placed once (stored
    /// in world space) or another count of copies.
    void set_instances(size_t mesh, std::span<const scene::Instance> placements);
    /// A host's own instance buffer for the casters' instanced mesh `mesh` (an engine keeps
    /// one): the module draws its copies from `buffer` (VERTEX_BUFFER usage; InstanceGpu
    /// records from `offset`, instance_record makes one) instead of its own. `bounds` are the
    /// copies' world bounds at rest, in the buffer's order, which the module culls by.
    struct HostInstances {
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceSize offset = 0;
        std::span<const scene::Bounds> bounds;
    };
    /// Draws mesh `mesh`'s copies from `instances` from the next frame on. The host keeps the
    /// buffer alive while frames draw it, makes its writes visible to vertex input before it
    /// submits one, and calls again when the copies move (their bounds) or their count
    /// changes. Waits for the queue first and recomputes V. Throws kmr::InputError for a mesh
    /// out of range or placed once (stored in world space), a null buffer or no bounds.
    void use_host_instances(size_t mesh, const HostInstances& instances);
    /// `placement` as a host's instance buffer holds it: its rows relative to the module's
    /// local origin and the wind phase the module would give it.
    InstanceGpu instance_record(const scene::Instance& placement) const;
    /// A host whose foliage moves by its own vertex code (its own wind, a skinned branch) hands
    /// the module the same motion: its vertex buffer of the casters' mesh `mesh`, which the sun
    /// rasters draw instead of the module's copy.
    struct HostVertices {
        VkBuffer buffer = VK_NULL_HANDLE; ///< VERTEX_BUFFER usage; CasterVertexGpu records from `offset`
        VkDeviceSize offset = 0;
        /// Metres the host's motion may take a vertex from its rest position: the module
        /// culls by the rest bounds widened by this much.
        float reach = 0.5f;
    };
    /// Draws mesh `mesh` (at full detail) from `vertices` from the next frame on: as many
    /// records as the mesh has vertices, vertex_records(mesh) at rest. The module's own wind
    /// still moves them by their wind fields: zero the weights if the host's positions already
    /// move. The module cannot see when the host's buffer changes: call invalidate() on each
    /// frame it did (kept levels would otherwise show the old pose). The host keeps the buffer
    /// alive while frames draw it and makes its writes visible to vertex input before it
    /// submits one. Waits for the queue first. Throws kmr::InputError for a mesh out of range or
    /// without triangles, a null buffer or a negative reach.
    void use_host_vertices(size_t mesh, const HostVertices& vertices);
    /// `mesh`'s vertices as the module's vertex buffer holds them (positions relative to the
    /// local origin for a mesh placed once, in its own space for an instanced one): where a
    /// host's own vertex buffer starts.
    std::vector<CasterVertexGpu> vertex_records(const scene::Mesh& mesh) const;
    /// Forgets the kept visibility, so the next frame recomputes it even if nothing changed.
    void invalidate();

    /// GPU time of record()'s passes, a few frames late (graph::Executor::timings in
    /// komorebi/graph/executor.hpp); record_view()'s come with each RecordedView.
    const graph::FrameTimings& timings();
    const sun::Shape& shape() const;

  private:
    struct Impl;                // src/module/module.cpp
    friend struct ModuleAccess; // src/module/module_access.hpp: what our own lit view reads (the casters)
    std::unique_ptr<Impl> impl_;
};

} // namespace kmr
