#include "passes/far_field_pass.hpp"

#include "passes/caster_draws.hpp"

namespace kmr {

namespace {

struct FarMapPush { // sun_map.vert's push block
    LightSpaceGpu ls;
    WindGpu wind;
    glm::vec4 material;
};
static_assert(sizeof(FarMapPush) <= 128);

struct FarMeanPush {
    int32_t reduce;
};

} // namespace

FarFieldPass::FarFieldPass(const vk::Context& ctx)
    : ctx_(ctx),
      mean_(ctx, "far_field_mean.comp",
            {{"transmittance", vk::Slot::SampledImage}, {"far_field", vk::Slot::StorageImage}}, sizeof(FarMeanPush)),
      sampler_(vk::create_clamped_sampler(ctx, VK_FILTER_NEAREST)) {
    vk::GraphicsPipelineDesc desc = sun_raster_desc("far_field.frag", sizeof(FarMapPush));
    desc.color_targets = {{kTransmittanceFormat, vk::Blend::Multiply}};
    raster_ = vk::create_graphics_pipeline(ctx, desc);
}

void FarFieldPass::record_map(VkCommandBuffer cmd, const GpuScene& scene, const std::vector<DrawRun>& draws,
                              const LightSpace& ls, VkImageView transmittance) const {
    VkRenderingAttachmentInfo target{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    target.imageView = transmittance;
    target.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    target.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    target.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    target.clearValue.color = {{1.0f, 1.0f, 1.0f, 1.0f}};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {ls.width, ls.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &target;
    vkCmdBeginRendering(cmd, &info);
    set_full_viewport(cmd, {ls.width, ls.height});
    FarMapPush push{pack(ls), WindGpu{}, {}}; // at rest
    draw_casters(ctx_, cmd, scene, raster_, draws, {}, [&](const GpuDraw& draw) {
        push.material = material_constants(draw.material);
        vkCmdPushConstants(cmd, raster_.layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
    });
    vkCmdEndRendering(cmd);
}

void FarFieldPass::record_mean(VkCommandBuffer cmd, VkImageView transmittance, VkImageView far_field, uint32_t width,
                               uint32_t height, uint32_t reduce) const {
    mean_.dispatch(cmd, {vk::sampled_image(transmittance, sampler_.get()), vk::storage_image(far_field)},
                   FarMeanPush{int32_t(reduce)}, vk::groups_2d(width, height, 8));
}

} // namespace kmr
