#pragma once
// The orthographic sun pass: draws every caster along L into the sun map.
// Outputs (both width x height of the LightSpace):
//   sums    RGBA32F: (sum opacity * depth, sum opacity, 0, transmittance T)
//   nearest RG32F:   (depth of the caster nearest the sun, -depth of the one farthest from
//                    it); (-1, -1e30) where none
// Depths are metres along L above LightSpace::d_min. The depth statistic the kernel pass
// uses is the opacity-weighted mean (sum / count), because it is linear: the SAT turns it
// into the mean occluder depth over any box in O(1). `nearest` serves receivers off the
// ground, which must ignore casters below themselves and their own surface.

#include "casters/gpu_scene.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "plan/light_space.hpp"

#include <vector>
#include <vulkan/vulkan.h>

namespace kmr {

class SunMapPass {
  public:
    static constexpr VkFormat kSumsFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    static constexpr VkFormat kNearestFormat = VK_FORMAT_R32G32_SFLOAT;

    explicit SunMapPass(const vk::Context& ctx);

    /// Records the pass for `draws` (runs of scene.draws()' instances). Both targets must be in
    /// COLOR_ATTACHMENT_OPTIMAL; they are cleared (T = 1, nearest = -1) and drawn into.
    void record(VkCommandBuffer cmd, const GpuScene& scene, const std::vector<DrawRun>& draws, const LightSpace& ls,
                const WindGpu& wind, VkImageView sums, VkImageView nearest) const;

  private:
    const vk::Context& ctx_;
    vk::Pipeline pipeline_;
};

} // namespace kmr
