#pragma once
// The far field's two passes (FarFieldPlan): the casters drawn along L into a map of the
// transmittance T alone (far_field.frag: the kernels' sums and depths are not needed), then
// T averaged over blocks of FarFieldPlan::kReduce texels into the R32F far field that
// komorebi_cascades.glsl gives ground receivers past the last level.

#include "casters/gpu_scene.hpp"
#include "komorebi/vk/compute_kernel.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"
#include "plan/light_space.hpp"

#include <vector>
#include <vulkan/vulkan.h>

namespace kmr {

class FarFieldPass {
  public:
    static constexpr VkFormat kTransmittanceFormat = VK_FORMAT_R16_SFLOAT; ///< the far sun map's T
    static constexpr VkFormat kFormat = VK_FORMAT_R32_SFLOAT;              ///< the far field's mean T

    explicit FarFieldPass(const vk::Context& ctx);

    /// Draws `draws` at rest along ls's L into `transmittance` (COLOR_ATTACHMENT_OPTIMAL, the
    /// light space's size), cleared to T = 1.
    void record_map(VkCommandBuffer cmd, const GpuScene& scene, const std::vector<DrawRun>& draws, const LightSpace& ls,
                    VkImageView transmittance) const;

    /// `transmittance` in SHADER_READ_ONLY_OPTIMAL, `far_field` (width x height) in GENERAL:
    /// each texel the mean T of its `reduce` x `reduce` block.
    void record_mean(VkCommandBuffer cmd, VkImageView transmittance, VkImageView far_field, uint32_t width,
                     uint32_t height, uint32_t reduce) const;

  private:
    const vk::Context& ctx_;
    vk::Pipeline raster_;
    vk::ComputeKernel mean_;
    vk::UniqueSampler sampler_;
};

} // namespace kmr
