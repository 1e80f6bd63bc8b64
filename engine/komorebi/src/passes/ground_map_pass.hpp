#pragma once
// Resamples light-space visibility onto the ground raster docs/design.md#ground-visibility-maps fixes (W x H R32F,
// row 0 = north edge), the map `komorebi-render --visibility-out` writes.

#include "komorebi/gpu_types.hpp"
#include "komorebi/vk/compute_kernel.hpp"
#include "plan/light_space.hpp"

#include <vulkan/vulkan.h>

namespace kmr {

class GroundMapPass {
  public:
    static constexpr VkFormat kFormat = VK_FORMAT_R32_SFLOAT;

    explicit GroundMapPass(const vk::Context& ctx);

    /// `visibility` in SHADER_READ_ONLY_OPTIMAL (sampled bilinearly), `ground` in GENERAL.
    /// `rect` is in world metres; `scale` multiplies V (0 skips the sun entirely).
    void record(VkCommandBuffer cmd, const LightSpace& ls, const GroundRect& rect, VkImageView visibility,
                VkImageView ground, uint32_t width, uint32_t height, float scale = 1.0f) const;

  private:
    vk::ComputeKernel kernel_;
    vk::UniqueSampler sampler_;
};

} // namespace kmr
