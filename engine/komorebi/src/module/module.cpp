#include "casters/gpu_scene.hpp"
#include "frame/dappled_light.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"
#include "module/frame_reuse.hpp"
#include "module/level_reuse.hpp"
#include "module/module_access.hpp"
#include "passes/copy_pass.hpp"
#include "plan/frame_plan.hpp"
#include "plan/light_space.hpp"

#include <array>
#include <optional>

namespace kmr {

namespace {

// Where receivers read the output images: the state visibility.export leaves them in, and in
// which a kept image waits for the frames that reuse it.
constexpr VkPipelineStageFlags2 kReaderStages =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
const graph::ResourceState kReadable{kReaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};

} // namespace

/// The module's state: its device, the uploaded casters, the passes, and what it keeps
/// between frames (output images in turn, the last frame for reuse, still levels).
struct Module::Impl {
    Impl(const vk::Context& context, std::unique_ptr<vk::Context> own, const sun::ShapeDesc& shape_desc,
         glm::dvec3 local_origin)
        : owned(std::move(own)), ctx(context), shape(sun::Shape::create(shape_desc)),
          origin(local_origin.x, 0.0, local_origin.z), executor(ctx, {kFramesInFlight}),
          view_executor(ctx, {kFramesInFlight}) {}

    /// What the last computed frame left for reuse: which path made it, its lighting and
    /// frame description, and the output image holding its V.
    enum class Path { Graph, Record };
    struct Kept {
        Path path = Path::Graph;
        Lighting lighting;
        DappledFrame frame;
        uint32_t output = 0; ///< index into outputs
    };

    Lighting lighting_of(const DappledFrame& frame) const;
    /// The kept frame when `settings` may reuse it on `path`, else null.
    const Kept* reusable(Path path, const DappledSettings& settings) const;
    /// Imports the next output image and adds visibility.export, which copies the frame's V into
    /// it (or clears it to the uniform V of a skipped frame); returns the written version.
    graph::ImageHandle add_export(graph::RenderGraph& graph, const DappledFrame& frame, uint32_t output);
    /// Imports a kept output image as the last frame left it (no pass touches it).
    graph::ImageHandle import_kept(graph::RenderGraph& graph, uint32_t output) const;
    /// Remembers the frame just declared for reuse (or forgets, for a skipped frame).
    void keep(Path path, const DappledSettings& settings, const Lighting& lighting, const DappledFrame& frame,
              uint32_t output);
    void forget() {
        reuse.forget();
        for (std::unique_ptr<ViewState>& v : views)
            if (v) v->last_plan.reset();
    }
    /// One camera's state between frames (View::slot).
    struct ViewState {
        explicit ViewState(const vk::Context& ctx) : level_reuse(ctx) {}
        LevelReuse level_reuse; ///< the images of the levels its plan keeps
        /// Its last plan: which levels it kept, for the next plan to reuse.
        std::optional<FramePlan> last_plan;
        uint64_t frames = 0; ///< its frames so far: they pick its buffers in turn
        /// record_view()'s masks, in turn (rewritten kFramesInFlight of its frames later).
        std::array<vk::Image, kFramesInFlight> masks;
    };
    /// The state of `slot`, made on first use; InputError past kMaxViewSlots.
    ViewState& view_state(uint32_t slot) {
        if (slot >= kMaxViewSlots)
            throw InputError("View::slot " + std::to_string(slot) + " is outside [0, " + std::to_string(kMaxViewSlots) +
                             ")");
        if (views.size() <= slot) views.resize(slot + 1);
        if (!views[slot]) views[slot] = std::make_unique<ViewState>(ctx);
        return *views[slot];
    }
    /// record_view() into `target` (the module's mask or the host's, of `target_usage`).
    RecordedView record_view(Module& module, VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view,
                             const HostMask& target, VkImageUsageFlags target_usage);

    std::unique_ptr<vk::Context> owned; ///< made from the host's HostVulkan (borrows its objects)
    const vk::Context& ctx;
    sun::Shape shape;
    glm::dvec3 origin;
    std::unique_ptr<GpuScene> scene;
    std::unique_ptr<DappledLight> dappled;
    graph::Executor executor;      ///< record()'s graphs
    graph::Executor view_executor; ///< record_view()'s (each executor runs once a frame)
    /// V of the last frames, used in turn: a frame's image is rewritten kFramesInFlight
    /// computed frames later (reused frames do not advance the turn).
    std::array<vk::Image, kFramesInFlight> outputs;
    uint64_t frame_count = 0;
    FrameReuse reuse;
    Kept kept;
    std::vector<std::unique_ptr<ViewState>> views; ///< by View::slot
};

const char* version_string() {
    return KOMOREBI_VERSION_STRING;
}

Module::Module(const vk::HostVulkan& host, const scene::Scene& casters, const sun::ShapeDesc& shape,
               glm::dvec3 local_origin) {
    auto ctx = std::make_unique<vk::Context>(host);
    const vk::Context& ref = *ctx;
    impl_ = std::make_unique<Impl>(ref, std::move(ctx), shape, local_origin);
    set_casters(casters);
}

Module::Module(const vk::Context& ctx, const scene::Scene& casters, const sun::ShapeDesc& shape,
               glm::dvec3 local_origin)
    : impl_(std::make_unique<Impl>(ctx, nullptr, shape, local_origin)) {
    set_casters(casters);
}

Module::~Module() {
    vkDeviceWaitIdle(impl_->ctx.device());
}

std::vector<const char*> Module::required_device_extensions() {
    return vk::Context::required_device_extensions();
}

void Module::enable_required_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                                      VkPhysicalDeviceVulkan13Features& f13) {
    vk::Context::enable_required_features(f10, f12, f13);
}

void Module::set_casters(const scene::Scene& casters) {
    Impl& m = *impl_;
    if (m.scene) vkQueueWaitIdle(m.ctx.queue());
    m.dappled.reset(); // it refers to the scene
    m.scene = std::make_unique<GpuScene>(m.ctx, casters, m.origin);
    m.dappled = std::make_unique<DappledLight>(m.ctx, *m.scene, m.shape);
    invalidate();
}

void Module::set_instances(size_t mesh, std::span<const scene::Instance> placements) {
    Impl& m = *impl_;
    vkQueueWaitIdle(m.ctx.queue()); // frames in flight may still draw the old placements
    m.scene->set_instances(mesh, placements);
    invalidate();
}

void Module::use_host_instances(size_t mesh, const HostInstances& instances) {
    Impl& m = *impl_;
    vkQueueWaitIdle(m.ctx.queue()); // frames in flight may still draw the old copies
    m.scene->use_host_instances(mesh, instances.buffer, instances.offset, instances.bounds);
    invalidate();
}

InstanceGpu Module::instance_record(const scene::Instance& placement) const {
    return gpu_instance(placement, impl_->origin);
}

void Module::use_host_vertices(size_t mesh, const HostVertices& vertices) {
    Impl& m = *impl_;
    vkQueueWaitIdle(m.ctx.queue()); // frames in flight may still draw the module's own vertices
    m.scene->use_host_vertices(mesh, vertices.buffer, vertices.offset, vertices.reach);
    invalidate();
}

std::vector<CasterVertexGpu> Module::vertex_records(const scene::Mesh& mesh) const {
    return kmr::vertex_records(mesh, impl_->origin);
}

void Module::invalidate() {
    impl_->forget();
}

const graph::FrameTimings& Module::timings() {
    return impl_->executor.timings();
}

const sun::Shape& Module::shape() const {
    return impl_->shape;
}

const GpuScene& ModuleAccess::scene(const Module& module) {
    return *module.impl_->scene;
}

Module::Lighting Module::Impl::lighting_of(const DappledFrame& frame) const {
    Lighting l;
    l.sun = frame.sun;
    if (!frame.sun.up) l.sun.scale = 0.0f;
    l.mapped = frame.active;
    l.uniform_visibility = frame.uniform_visibility;
    if (!frame.active) return l;
    const LightSpace& ls = frame.ls;
    l.light_space = ls;
    l.shader_constants = pack(ls);
    // Rows of (u, v, depth): u = (a - a0) / width_m, v = (b0 - b) / height_m with
    // a = (p - o).R, b = (p - o).U, depth = (p - o).L - d_min.
    const double w = ls.width * ls.texel, h = ls.height * ls.texel;
    glm::dmat4 m(0.0);
    const glm::dvec3 rows[3] = {ls.R / w, -ls.U / h, ls.L};
    const double offsets[3] = {-glm::dot(ls.origin, ls.R) / w - ls.a0 / w, glm::dot(ls.origin, ls.U) / h + ls.b0 / h,
                               -glm::dot(ls.origin, ls.L) - ls.d_min};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m[c][r] = rows[r][c]; // glm is column-major
        m[3][r] = offsets[r];
    }
    m[3][3] = 1.0;
    l.world_to_light = m;
    return l;
}

const Module::Impl::Kept* Module::Impl::reusable(Path path, const DappledSettings& settings) const {
    return kept.path == path && reuse.reusable(settings) ? &kept : nullptr;
}

void Module::Impl::keep(Path path, const DappledSettings& settings, const Lighting& lighting, const DappledFrame& frame,
                        uint32_t output) {
    if (!frame.active) { // nothing worth keeping: a skipped frame costs nothing anyway
        reuse.forget();
        return;
    }
    kept = {path, lighting, frame, output};
    reuse.kept(settings);
}

graph::ImageHandle Module::Impl::import_kept(graph::RenderGraph& graph, uint32_t output) const {
    const vk::Image& image = outputs[output];
    graph::ImportedImage import;
    import.image = image.handle();
    import.view = image.view();
    import.desc = {image.desc().width, image.desc().height, SunKernelPass::kVisibilityFormat, 1, image.desc().usage};
    import.initial = kReadable;
    import.final = kReadable;
    return graph.import_image("komorebi.visibility", import);
}

graph::ImageHandle Module::Impl::add_export(graph::RenderGraph& graph, const DappledFrame& frame, uint32_t output) {
    const uint32_t w = frame.active ? frame.ls.width : 1, h = frame.active ? frame.ls.height : 1;
    vk::Image& target = outputs[output];
    if (target.desc().width != w || target.desc().height != h)
        target = vk::Image(
            ctx, {w, h, SunKernelPass::kVisibilityFormat,
                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1,
                  "komorebi.visibility"});
    graph::ImportedImage import;
    import.image = target.handle();
    import.view = target.view();
    import.desc = {w, h, SunKernelPass::kVisibilityFormat, 1, target.desc().usage};
    // Overwritten whole, after the reads of the frame that used it kFramesInFlight frames ago.
    import.initial = {kReaderStages, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
    import.final = kReadable;
    graph::ImageHandle exported = graph.import_image("komorebi.visibility", import);

    struct ExportData {
        graph::ImageHandle from, to;
    };
    const ExportData& e = graph.add_pass<ExportData>(
        "visibility.export", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, ExportData& d) {
            if (frame.active) {
                d.from = b.transfer_src(frame.visibility);
            }
            d.to = b.transfer_dst(exported);
        },
        [active = frame.active, v = frame.uniform_visibility, w, h](const ExportData& d, graph::PassContext& c) {
            if (!active) { // a skipped frame: V = 0 (sun down) or 1 (no caster)
                VkClearColorValue zero{{v, v, v, v}};
                VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(c.cmd(), c.image(d.to), c.layout(d.to), &zero, 1, &range);
                return;
            }
            copy_image(c, d.from, d.to, {w, h});
        });
    // Kept for later frames even if this frame's host passes do not read it.
    graph.mark_output(e.to);
    return e.to;
}

Module::GraphFrame Module::add_to_graph(graph::RenderGraph& graph, const DappledSettings& settings) {
    GraphFrame f;
    if (const Impl::Kept* kept = impl_->reusable(Impl::Path::Graph, settings)) {
        static_cast<Lighting&>(f) = kept->lighting;
        f.reused = true;
        f.passes = kept->frame; // its description; the handles belonged to that frame's graph
        f.passes.sun_map = f.passes.nearest = f.passes.tiles = {};
        f.passes.skipped = "nothing changed since the last frame: its visibility is reused";
        f.visibility = f.passes.visibility = impl_->import_kept(graph, kept->output);
        return f;
    }
    f.passes = impl_->dappled->add_passes(graph, settings);
    static_cast<Lighting&>(f) = impl_->lighting_of(f.passes);
    if (f.passes.active) {
        const uint32_t output = uint32_t(impl_->frame_count++ % kFramesInFlight);
        f.visibility = impl_->add_export(graph, f.passes, output);
        impl_->keep(Impl::Path::Graph, settings, f, f.passes, output);
    } else {
        impl_->keep(Impl::Path::Graph, settings, f, f.passes, 0);
    }
    return f;
}

ViewFrame Module::add_view_to_graph(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                                    VkExtent2D extent) {
    Impl& m = *impl_;
    Impl::ViewState& state = m.view_state(view.slot);
    const ViewPlanInput input{view.camera, extent.width, extent.height, view.cascades, true};
    FramePlan plan =
        plan_view(settings, input, m.shape, m.scene->summary(), state.last_plan ? &*state.last_plan : nullptr);
    state.level_reuse.begin_frame();
    const uint64_t buffers = view.slot * kFramesInFlight + state.frames++ % kFramesInFlight;
    ViewFrame frame = m.dappled->declare_view(graph, plan, view, extent, buffers, &state.level_reuse);
    state.last_plan = std::move(plan);
    return frame;
}

graph::ImageHandle Module::add_ground_map(graph::RenderGraph& graph, const GraphFrame& frame, const GroundRect& rect,
                                          graph::ImageHandle ground) {
    DappledFrame f = frame.passes;
    f.active = frame.mapped;
    f.visibility = frame.visibility; // the exported (or kept) image: it outlives the frame
    return impl_->dappled->add_ground_map(graph, f, rect, ground);
}

void Module::set_shape(const sun::ShapeDesc& shape) {
    sun::Shape created = sun::Shape::create(shape);
    vkQueueWaitIdle(impl_->ctx.queue());
    impl_->shape = std::move(created);
    impl_->dappled = std::make_unique<DappledLight>(impl_->ctx, *impl_->scene, impl_->shape);
    invalidate();
}

Module::RecordedView Module::Impl::record_view(Module& module, VkCommandBuffer cmd, const DappledSettings& settings,
                                               const HostView& view, const HostMask& target,
                                               VkImageUsageFlags target_usage) {
    const HostDepth& d = view.depth;
    if (!d.image || !d.view || !d.extent.width || !d.extent.height)
        throw InputError("record_view: the depth buffer needs an image, a view and a non-zero extent");
    graph::RenderGraph graph;
    graph::ImportedImage depth;
    depth.image = d.image;
    depth.view = d.view;
    depth.desc = {d.extent.width, d.extent.height, d.format, 1, d.usage};
    if (d.as_left.layout == VK_IMAGE_LAYOUT_UNDEFINED)
        throw InputError("record_view: HostDepth::as_left.layout is UNDEFINED: name the layout the host's depth "
                         "pass left the depth buffer in (its contents would be discarded)");
    if (d.wanted_back && d.wanted_back->layout == VK_IMAGE_LAYOUT_UNDEFINED)
        throw InputError("record_view: HostDepth::wanted_back.layout is UNDEFINED: an image cannot be taken to "
                         "UNDEFINED; leave wanted_back unset to get the depth back as it was left");
    depth.initial = d.as_left;
    depth.final = d.wanted_back.value_or(d.as_left);
    ViewRequest request;
    static_cast<View&>(request) = view;
    request.depth = graph.import_image("host_depth", depth);
    const ViewFrame frame = module.add_view_to_graph(graph, settings, request, d.extent);

    graph::ImportedImage out;
    out.image = target.image;
    out.view = target.view;
    out.desc = {d.extent.width, d.extent.height, ViewVisibilityPass::kMaskFormat, 1, target_usage};
    out.initial = target.as_left;
    out.final = target.wanted_back;
    graph.mark_output(add_copy_pass(graph, "view_visibility.export", frame.mask,
                                    graph.import_image("komorebi.view_mask", out), d.extent));
    view_executor.execute(view_executor.compile(graph), cmd);

    RecordedView r;
    r.sun = frame.sun;
    r.levels = uint32_t(frame.levels.size());
    r.levels_reused = frame.levels_reused;
    for (const DappledFrame& level : frame.levels)
        r.level_reports.push_back(
            {level.method, level.method_reason, level.off_ground.name, level.texels.kept > 0, level.texels});
    r.timings = view_executor.timings();
    r.image = target.image;
    r.view = target.view;
    r.layout = target.wanted_back.layout;
    r.extent = d.extent;
    return r;
}

Module::RecordedView Module::record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view) {
    const VkExtent2D extent = view.depth.extent;
    Impl::ViewState& state = impl_->view_state(view.slot);
    vk::Image& mask = state.masks[state.frames % kFramesInFlight];
    if (extent.width && extent.height && (mask.desc().width != extent.width || mask.desc().height != extent.height))
        // The image replaced was last written kFramesInFlight calls ago: that frame has finished.
        mask = vk::Image(
            impl_->ctx, {extent.width, extent.height, ViewVisibilityPass::kMaskFormat,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         1, "komorebi.view_mask"});
    // Overwritten whole, after the reads of the frame that used it kFramesInFlight frames ago.
    const HostMask own{
        mask.handle(), mask.view(), {kReaderStages, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED}, kReadable};
    return impl_->record_view(*this, cmd, settings, view, own, mask.desc().usage);
}

Module::RecordedView Module::record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view,
                                         const HostMask& mask) {
    if (!mask.image || !mask.view) throw InputError("record_view: the host's mask needs an image and a view");
    if (mask.wanted_back.layout == VK_IMAGE_LAYOUT_UNDEFINED)
        throw InputError("record_view: HostMask::wanted_back.layout is UNDEFINED: name the layout the host's "
                         "passes read the mask in (say SHADER_READ_ONLY_OPTIMAL)");
    return impl_->record_view(*this, cmd, settings, view, mask, VK_IMAGE_USAGE_TRANSFER_DST_BIT);
}

Module::RecordedFrame Module::record(VkCommandBuffer cmd, const DappledSettings& settings) {
    RecordedFrame out;
    uint32_t output = 0;
    if (const Impl::Kept* kept = impl_->reusable(Impl::Path::Record, settings)) {
        // Nothing to record: the kept image already holds this frame's V, readable.
        static_cast<Lighting&>(out) = kept->lighting;
        out.reused = true;
        output = kept->output;
    } else {
        graph::RenderGraph graph;
        DappledFrame frame = impl_->dappled->add_passes(graph, settings);
        static_cast<Lighting&>(out) = impl_->lighting_of(frame);
        output = uint32_t(impl_->frame_count++ % kFramesInFlight);
        impl_->add_export(graph, frame, output);
        impl_->executor.execute(impl_->executor.compile(graph), cmd);
        impl_->keep(Impl::Path::Record, settings, out, frame, output);
    }
    const vk::Image& target = impl_->outputs[output];
    out.image = target.handle();
    out.view = target.view();
    out.extent = {target.desc().width, target.desc().height};
    return out;
}

} // namespace kmr
