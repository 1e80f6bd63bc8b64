#include "passes/slab_raster_pass.hpp"

#include "passes/caster_draws.hpp"

#include <string>

namespace kmr {

namespace {

/// Mirrors the push block of shaders/methods/sun_layers.frag (sun_map.vert reads its first 112 bytes).
struct LayersPush {
    LightSpaceGpu ls;
    WindGpu wind;
    glm::vec4 material;
    glm::vec4 slabs;
};
static_assert(sizeof(LayersPush) <= 128);

} // namespace

const vk::Pipeline& SlabRasterPass::pipeline(int count) {
    vk::Pipeline& p = raster_.at(size_t(count));
    if (!p.pipeline) {
        vk::GraphicsPipelineDesc desc = sun_raster_desc("sun_layers.frag", sizeof(LayersPush));
        desc.color_targets.assign(size_t(count), {kFormat, vk::Blend::AddRgbMultiplyA});
        p = vk::create_graphics_pipeline(ctx_, desc);
    }
    return p;
}

SlabMaps SlabRasterPass::add(graph::RenderGraph& graph, const LightSpace& ls, const WindGpu& wind, const SlabPlan& plan,
                             const std::vector<DrawRun>& draws) {
    pipeline(plan.count); // made while the frame is declared, not while it records
    struct SlabsData {
        SlabMaps maps;
    };
    return graph
        .add_pass<SlabsData>(
            "sun.layers", graph::PassKind::Graphics,
            [&](graph::PassBuilder& b, SlabsData& d) {
                for (int i = 0; i < plan.count; ++i)
                    d.maps[i] =
                        b.color_output(b.create_image("sun_slab." + std::to_string(i), {ls.width, ls.height, kFormat}));
            },
            [this, ls, wind, plan, draws](const SlabsData& d, graph::PassContext& c) {
                record(c.cmd(), ls, wind, plan, draws, d.maps, c);
            })
        .maps;
}

void SlabRasterPass::record(VkCommandBuffer cmd, const LightSpace& ls, const WindGpu& wind, const SlabPlan& plan,
                            const std::vector<DrawRun>& draws, const SlabMaps& maps, graph::PassContext& c) {
    const vk::Pipeline& p = pipeline(plan.count);
    std::vector<VkRenderingAttachmentInfo> targets(size_t(plan.count), {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO});
    for (int i = 0; i < plan.count; ++i) {
        targets[i].imageView = c.view(maps[i]);
        targets[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        targets[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        targets[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        targets[i].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    }
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {ls.width, ls.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = uint32_t(plan.count);
    info.pColorAttachments = targets.data();
    vkCmdBeginRendering(cmd, &info);
    set_full_viewport(cmd, {ls.width, ls.height});
    LayersPush push{pack(ls), wind, {}, {plan.lowest, plan.per_metre, float(plan.count), 0.0f}};
    draw_casters(ctx_, cmd, scene_, p, draws, {}, [&](const GpuDraw& draw) {
        push.material = material_constants(draw.material);
        vkCmdPushConstants(cmd, p.layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
    });
    vkCmdEndRendering(cmd);
}

} // namespace kmr
