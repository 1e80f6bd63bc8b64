#pragma once
// The engine-shaped sample's stand-in for a host renderer, in plain Vulkan with Vulkan 1.0-style
// render passes: a depth pre-pass, then (after Komorebi's passes) a lit pass that loads that
// depth read-only and multiplies the sun by Komorebi's mask. Nothing here is Komorebi's but
// the mask it samples.

#include "host_vulkan_device.hpp"
#include "komorebi/scene/scene.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::samples {

class HostRenderer {
  public:
    /// The depth buffer's layouts between the passes, as a Vulkan 1.0 host names them.
    static constexpr VkImageLayout kDepthWritten = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    static constexpr VkImageLayout kDepthReadOnly = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
    static constexpr VkImageUsageFlags kDepthUsage =
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT; // SAMPLED: Komorebi reads it

    /// Uploads the opaque meshes of `scene` that the host draws (world space, one copy each) and
    /// loads host_scene.vert.spv and host_lit.frag.spv from `spirv_dir`.
    HostRenderer(const HostDevice& device, const scene::Scene& scene, VkExtent2D extent, const std::string& spirv_dir);
    ~HostRenderer();
    HostRenderer(const HostRenderer&) = delete;
    HostRenderer& operator=(const HostRenderer&) = delete;

    /// Clears and writes the depth buffer; leaves it in kDepthWritten after late fragment tests.
    void depth_prepass(VkCommandBuffer cmd, const glm::mat4& view_proj) const;
    /// Shades every mesh into the colour image (left in TRANSFER_SRC_OPTIMAL), testing against the
    /// depth buffer in kDepthReadOnly; `mask` is sampled per pixel (SHADER_READ_ONLY_OPTIMAL).
    void lit_pass(VkCommandBuffer cmd, const glm::mat4& view_proj, glm::vec4 sun, VkImageView mask) const;

    VkImage depth_image() const { return depth_.image(); }
    VkImageView depth_view() const { return depth_.view(); }
    VkImage colour_image() const { return colour_.image(); }
    VkExtent2D extent() const { return extent_; }

  private:
    struct Draw {
        uint32_t first_vertex, vertex_count;
        glm::vec4 albedo;
    };
    void create_render_passes();
    void create_pipelines(const std::string& spirv_dir);
    void draw_meshes(VkCommandBuffer cmd, const glm::mat4& view_proj, glm::vec4 sun) const;
    void destroy();

    const HostDevice& device_;
    VkExtent2D extent_;
    HostImage depth_, colour_;
    VkBuffer vertices_ = VK_NULL_HANDLE;
    VkDeviceMemory vertex_memory_ = VK_NULL_HANDLE;
    std::vector<Draw> draws_;
    VkRenderPass depth_pass_ = VK_NULL_HANDLE, lit_pass_ = VK_NULL_HANDLE;
    VkFramebuffer depth_framebuffer_ = VK_NULL_HANDLE, lit_framebuffer_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
    VkDescriptorSet mask_set_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline depth_pipeline_ = VK_NULL_HANDLE, lit_pipeline_ = VK_NULL_HANDLE;
};

} // namespace kmr::samples
