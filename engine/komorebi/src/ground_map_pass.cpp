#include "komorebi/ground_map_pass.hpp"

#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

namespace kmr {

namespace {

struct GroundPush {
    LightSpaceGpu ls;
    glm::vec4 rect;
    glm::vec4 scale;
};

} // namespace

GroundMapPass::GroundMapPass(const vk::Context& ctx) : ctx_(ctx) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    pipeline_ = vk::create_compute_pipeline(ctx, "ground_map.comp",
                                            {vk::binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cs),
                                             vk::binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs)},
                                            sizeof(GroundPush));
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    sampler_ = vk::UniqueSampler(ctx.device(), sampler);
}

void GroundMapPass::record(VkCommandBuffer cmd, const LightSpace& ls, const GroundRect& rect, VkImageView visibility,
                           VkImageView ground, uint32_t width, uint32_t height, float scale) const {
    VkDescriptorImageInfo v{sampler_.get(), visibility, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo g{VK_NULL_HANDLE, ground, VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    writes[0].dstBinding = 0;
    writes[0].descriptorCount = 1;
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[0].pImageInfo = &v;
    writes[1].dstBinding = 1;
    writes[1].descriptorCount = 1;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    writes[1].pImageInfo = &g;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, {writes[0], writes[1]});
    // Positions on the GPU are relative to the light space's local origin.
    GroundPush push{pack(ls),
                    glm::vec4(float(rect.x0 - ls.origin.x), float(rect.z0 - ls.origin.z), float(rect.x1 - ls.origin.x),
                              float(rect.z1 - ls.origin.z)),
                    glm::vec4(scale, 0, 0, 0)};
    vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (width + 7) / 8, (height + 7) / 8, 1);
}

} // namespace kmr
