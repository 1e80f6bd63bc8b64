#include "passes/sun_map_pass.hpp"

#include "komorebi/vk/context.hpp"
#include "passes/caster_draws.hpp"

namespace kmr {

namespace {

struct SunMapPush {
    LightSpaceGpu ls;
    WindGpu wind;
    glm::vec4 material;
};
static_assert(sizeof(SunMapPush) <= 128);

} // namespace

SunMapPass::SunMapPass(const vk::Context& ctx) : ctx_(ctx) {
    vk::GraphicsPipelineDesc desc = sun_raster_desc("sun_map.frag", sizeof(SunMapPush));
    desc.color_targets = {{kSumsFormat, vk::Blend::AddRgbMultiplyA}, {kNearestFormat, vk::Blend::Max}};
    pipeline_ = vk::create_graphics_pipeline(ctx, desc);
}

void SunMapPass::record(VkCommandBuffer cmd, const GpuScene& scene, const std::vector<DrawRun>& draws,
                        const LightSpace& ls, const WindGpu& wind, VkImageView sums, VkImageView nearest) const {
    VkRenderingAttachmentInfo targets[2] = {{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO},
                                            {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO}};
    targets[0].imageView = sums;
    targets[0].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    targets[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    targets[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    targets[0].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    targets[1] = targets[0];
    targets[1].imageView = nearest;
    targets[1].clearValue.color = {{-1.0f, -1e30f, 0.0f, 0.0f}};

    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {ls.width, ls.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = 2;
    info.pColorAttachments = targets;
    vkCmdBeginRendering(cmd, &info);
    set_full_viewport(cmd, {ls.width, ls.height});
    SunMapPush push{pack(ls), wind, {}};
    draw_casters(ctx_, cmd, scene, pipeline_, draws, {}, [&](const GpuDraw& draw) {
        push.material = material_constants(draw.material);
        vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
    });
    vkCmdEndRendering(cmd);
}

} // namespace kmr
