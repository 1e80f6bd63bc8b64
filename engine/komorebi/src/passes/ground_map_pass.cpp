#include "passes/ground_map_pass.hpp"

#include "kernel_push.h"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

namespace kmr {

GroundMapPass::GroundMapPass(const vk::Context& ctx)
    : kernel_(ctx, "ground_map.comp", {{"visibility", vk::Slot::SampledImage}, {"ground", vk::Slot::StorageImage}},
              sizeof(gpu::GroundMapPush)) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    sampler_ = vk::UniqueSampler(ctx.device(), sampler);
}

void GroundMapPass::record(VkCommandBuffer cmd, const LightSpace& ls, const GroundRect& rect, VkImageView visibility,
                           VkImageView ground, uint32_t width, uint32_t height, float scale) const {
    // Positions on the GPU are relative to the light space's local origin.
    const gpu::GroundMapPush push{pack(ls),
                                  float(rect.x0 - ls.origin.x),
                                  float(rect.z0 - ls.origin.z),
                                  float(rect.x1 - ls.origin.x),
                                  float(rect.z1 - ls.origin.z),
                                  scale,
                                  0.0f,
                                  0.0f,
                                  0.0f};
    kernel_.dispatch(cmd, {vk::sampled_image(visibility, sampler_.get()), vk::storage_image(ground)}, push,
                     vk::groups_2d(width, height, 8));
}

} // namespace kmr
