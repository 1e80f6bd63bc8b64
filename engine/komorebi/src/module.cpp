#include "komorebi/komorebi.hpp"

namespace kmr {

const char* version_string() { return KOMOREBI_VERSION_STRING; }

Module::Module(const vk::Context& ctx, const scene::Scene& casters, const sun::ShapeDesc& shape,
               glm::dvec3 local_origin)
    : ctx_(ctx), executor_(ctx, {kFramesInFlight}) {
    const sun::Shape validated = sun::Shape::create(shape);
    scene_ = std::make_unique<GpuScene>(ctx, casters, glm::dvec3(local_origin.x, 0.0, local_origin.z));
    dappled_ = std::make_unique<DappledLight>(ctx, *scene_, validated);
}

Module::~Module() { vkDeviceWaitIdle(ctx_.device()); }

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
        for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c]; // glm is column-major
        m[3][r] = offsets[r];
    }
    m[3][3] = 1.0;
    l.world_to_light = m;
    return l;
}

Module::GraphFrame Module::add_to_graph(graph::RenderGraph& graph, const DappledSettings& settings) {
    GraphFrame f;
    f.passes = dappled_->add_passes(graph, settings);
    static_cast<Lighting&>(f) = lighting_of(f.passes);
    f.visibility = f.passes.visibility;
    return f;
}

Module::RecordedFrame Module::record(VkCommandBuffer cmd, const DappledSettings& settings) {
    graph::RenderGraph graph;
    DappledFrame frame = dappled_->add_passes(graph, settings);
    RecordedFrame out;
    static_cast<Lighting&>(out) = lighting_of(frame);

    // The frame's output image: reused kFramesInFlight frames later, when the host has
    // finished the frame that last read it.
    const uint32_t w = frame.active ? frame.ls.width : 1, h = frame.active ? frame.ls.height : 1;
    vk::Image& target = outputs_[frame_++ % kFramesInFlight];
    if (target.desc().width != w || target.desc().height != h)
        target = vk::Image(ctx_, {w, h, SunKernelPass::kVisibilityFormat,
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, "komorebi.visibility"});
    graph::ImportedImage import;
    import.image = target.handle();
    import.view = target.view();
    import.desc = {w, h, SunKernelPass::kVisibilityFormat, 1, target.desc().usage};
    import.initial = {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE,
                      VK_IMAGE_LAYOUT_UNDEFINED};
    import.final = {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    graph::ImageHandle exported = graph.import_image("komorebi.visibility", import);

    struct ExportData { graph::ImageHandle from, to; };
    const ExportData& e = graph.add_pass<ExportData>(
        "kernel.export", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, ExportData& d) {
            if (frame.active) {
                d.from = frame.visibility;
                b.transfer_src(d.from);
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
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.dstSubresource = region.srcSubresource;
            region.extent = {w, h, 1};
            vkCmdCopyImage(c.cmd(), c.image(d.from), c.layout(d.from), c.image(d.to), c.layout(d.to), 1, &region);
        });
    graph.mark_output(e.to);
    executor_.execute(executor_.compile(graph), cmd);

    out.image = target.handle();
    out.view = target.view();
    out.extent = {w, h};
    return out;
}

} // namespace kmr
