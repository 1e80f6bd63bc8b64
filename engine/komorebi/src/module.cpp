#include "komorebi/base/error.hpp"
#include "komorebi/copy_pass.hpp"
#include "komorebi/komorebi.hpp"

namespace kmr {

namespace {

// Where receivers read the output images: the state kernel.export leaves them in, and in
// which a kept image waits for the frames that reuse it.
constexpr VkPipelineStageFlags2 kReaderStages =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
const graph::ResourceState kReadable{kReaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};

} // namespace

const char* version_string() {
    return KOMOREBI_VERSION_STRING;
}

Module::Module(const vk::Context& ctx, const scene::Scene& casters, const sun::ShapeDesc& shape,
               glm::dvec3 local_origin)
    : ctx_(ctx), shape_(sun::Shape::create(shape)), origin_(local_origin.x, 0.0, local_origin.z),
      executor_(ctx, {kFramesInFlight}), view_executor_(ctx, {kFramesInFlight}), level_reuse_(ctx) {
    set_casters(casters);
}

Module::~Module() {
    vkDeviceWaitIdle(ctx_.device());
}

void Module::set_casters(const scene::Scene& casters) {
    if (scene_) vkQueueWaitIdle(ctx_.queue());
    dappled_.reset(); // it refers to the scene
    scene_ = std::make_unique<GpuScene>(ctx_, casters, origin_);
    dappled_ = std::make_unique<DappledLight>(ctx_, *scene_, shape_);
    invalidate();
}

Module::Lighting Module::lighting_of(const DappledFrame& frame) const {
    Lighting l;
    l.sun_up = frame.sun_up;
    l.mapped = frame.active;
    l.uniform_visibility = frame.uniform_visibility;
    l.sun_scale = frame.sun_up ? frame.sun_scale : 0.0f;
    if (frame.sun_up) l.sun_direction = frame.ls.L; // fitted also when no caster is in the way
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

const Module::Kept* Module::reusable(Path path, const DappledSettings& settings) const {
    return kept_.path == path && reuse_.reusable(settings) ? &kept_ : nullptr;
}

void Module::keep(Path path, const DappledSettings& settings, const Lighting& lighting, const DappledFrame& frame,
                  uint32_t output) {
    if (!frame.active) { // nothing worth keeping: a skipped frame costs nothing anyway
        reuse_.forget();
        return;
    }
    kept_ = {path, lighting, frame, output};
    reuse_.kept(settings);
}

graph::ImageHandle Module::import_kept(graph::RenderGraph& graph, uint32_t output) const {
    const vk::Image& image = outputs_[output];
    graph::ImportedImage import;
    import.image = image.handle();
    import.view = image.view();
    import.desc = {image.desc().width, image.desc().height, SunKernelPass::kVisibilityFormat, 1, image.desc().usage};
    import.initial = kReadable;
    import.final = kReadable;
    return graph.import_image("komorebi.visibility", import);
}

graph::ImageHandle Module::add_export(graph::RenderGraph& graph, const DappledFrame& frame, uint32_t output) {
    const uint32_t w = frame.active ? frame.ls.width : 1, h = frame.active ? frame.ls.height : 1;
    vk::Image& target = outputs_[output];
    if (target.desc().width != w || target.desc().height != h)
        target = vk::Image(
            ctx_, {w, h, SunKernelPass::kVisibilityFormat,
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
        "kernel.export", graph::PassKind::Transfer,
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
    if (const Kept* kept = reusable(Path::Graph, settings)) {
        static_cast<Lighting&>(f) = kept->lighting;
        f.reused = true;
        f.passes = kept->frame; // its description; the handles belonged to that frame's graph
        f.passes.sun_map = f.passes.nearest = f.passes.tiles = {};
        f.passes.skipped = "nothing changed since the last frame: its visibility is reused";
        f.visibility = f.passes.visibility = import_kept(graph, kept->output);
        return f;
    }
    f.passes = dappled_->add_passes(graph, settings);
    static_cast<Lighting&>(f) = lighting_of(f.passes);
    if (f.passes.active) {
        const uint32_t output = uint32_t(frame_++ % kFramesInFlight);
        f.visibility = add_export(graph, f.passes, output);
        keep(Path::Graph, settings, f, f.passes, output);
    } else {
        keep(Path::Graph, settings, f, f.passes, 0);
    }
    return f;
}

ViewFrame Module::add_view_to_graph(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                                    VkExtent2D extent) {
    return dappled_->add_view(graph, settings, view, extent, view_frame_++, &level_reuse_);
}

graph::ImageHandle Module::add_ground_map(graph::RenderGraph& graph, const GraphFrame& frame, const GroundRect& rect,
                                          graph::ImageHandle ground) {
    DappledFrame f = frame.passes;
    f.active = frame.mapped;
    f.visibility = frame.visibility; // the exported (or kept) image: it outlives the frame
    return dappled_->add_ground_map(graph, f, rect, ground);
}

void Module::set_shape(const sun::ShapeDesc& shape) {
    sun::Shape created = sun::Shape::create(shape);
    vkQueueWaitIdle(ctx_.queue());
    shape_ = std::move(created);
    dappled_ = std::make_unique<DappledLight>(ctx_, *scene_, shape_);
    invalidate();
}

Module::RecordedView Module::record_view(VkCommandBuffer cmd, const DappledSettings& settings, const HostView& view) {
    const HostDepth& d = view.depth;
    if (!d.image || !d.view || !d.extent.width || !d.extent.height)
        throw InputError("record_view: the depth buffer needs an image, a view and a non-zero extent");
    graph::RenderGraph graph;
    graph::ImportedImage depth;
    depth.image = d.image;
    depth.view = d.view;
    depth.desc = {d.extent.width, d.extent.height, d.format, 1, d.usage};
    depth.initial = depth.final = d.state;
    ViewRequest request;
    request.camera = view.camera;
    request.transform = view.transform;
    request.cascades = view.cascades;
    request.depth = graph.import_image("host_depth", depth);
    const ViewFrame frame = add_view_to_graph(graph, settings, request, d.extent);

    vk::Image& mask = view_masks_[view_frame_ % kFramesInFlight];
    if (mask.desc().width != d.extent.width || mask.desc().height != d.extent.height)
        mask = vk::Image(
            ctx_, {d.extent.width, d.extent.height, ViewVisibilityPass::kMaskFormat,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1,
                   "komorebi.view_mask"});
    graph::ImportedImage out;
    out.image = mask.handle();
    out.view = mask.view();
    out.desc = {d.extent.width, d.extent.height, ViewVisibilityPass::kMaskFormat, 1, mask.desc().usage};
    // Overwritten whole, after the reads of the frame that used it kFramesInFlight frames ago.
    out.initial = {kReaderStages, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
    out.final = kReadable;
    graph.mark_output(add_copy_pass(graph, "view_visibility.export", frame.mask,
                                    graph.import_image("komorebi.view_mask", out), d.extent));
    view_executor_.execute(view_executor_.compile(graph), cmd);

    RecordedView r;
    r.sun_up = frame.sun_up;
    r.sun_scale = frame.sun_scale;
    r.sun_direction = frame.sun_direction;
    r.levels = uint32_t(frame.levels.size());
    r.levels_reused = frame.levels_reused;
    r.image = mask.handle();
    r.view = mask.view();
    r.extent = d.extent;
    return r;
}

Module::RecordedFrame Module::record(VkCommandBuffer cmd, const DappledSettings& settings) {
    RecordedFrame out;
    uint32_t output = 0;
    if (const Kept* kept = reusable(Path::Record, settings)) {
        // Nothing to record: the kept image already holds this frame's V, readable.
        static_cast<Lighting&>(out) = kept->lighting;
        out.reused = true;
        output = kept->output;
    } else {
        graph::RenderGraph graph;
        DappledFrame frame = dappled_->add_passes(graph, settings);
        static_cast<Lighting&>(out) = lighting_of(frame);
        output = uint32_t(frame_++ % kFramesInFlight);
        add_export(graph, frame, output);
        executor_.execute(executor_.compile(graph), cmd);
        keep(Path::Record, settings, out, frame, output);
    }
    const vk::Image& target = outputs_[output];
    out.image = target.handle();
    out.view = target.view();
    out.extent = {target.desc().width, target.desc().height};
    return out;
}

} // namespace kmr
