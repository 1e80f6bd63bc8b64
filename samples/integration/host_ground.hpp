#pragma once
// The integration samples' stand-in for a host engine's own shading: a compute pipeline
// built with plain Vulkan (not Komorebi's helpers) from host_ground.comp, which includes
// komorebi_visibility.glsl, and a dispatch that shades a ground raster from the module's
// visibility image.

#include "komorebi/komorebi.hpp"

#include <string>
#include <vulkan/vulkan.h>

namespace kmr::samples {

class HostGroundShader {
  public:
    /// Loads host_ground.comp.spv from `spirv_path`.
    HostGroundShader(VkDevice device, const std::string& spirv_path);
    ~HostGroundShader();
    HostGroundShader(const HostGroundShader&) = delete;
    HostGroundShader& operator=(const HostGroundShader&) = delete;

    /// Shades `rect` (world metres) into `target` (RGBA8, GENERAL) from `visibility`
    /// (SHADER_READ_ONLY_OPTIMAL).
    void dispatch(VkCommandBuffer cmd, const Module::Lighting& lighting, glm::dvec3 origin, const GroundRect& rect,
                  VkImageView visibility, VkImageView target, VkExtent2D extent) const;

  private:
    VkDevice device_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

} // namespace kmr::samples
