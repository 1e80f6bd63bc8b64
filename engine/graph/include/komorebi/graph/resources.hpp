#pragma once
// Descriptions of the resources a graph uses: transients the graph creates (and may alias
// in memory) and imported ones (a swapchain image, a host engine's texture) that arrive in
// one state and must be left in another.

#include <cstdint>
#include <vulkan/vulkan.h>

namespace kmr::graph {

/// A transient or imported 2D image with one array layer.
struct ImageDesc {
    uint32_t width = 0;
    uint32_t height = 0;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t mip_levels = 1;
    /// Transients: extra usage bits on top of those the graph derives from every declared
    /// access. Imported: the usage the image was created with (checked against each access).
    VkImageUsageFlags usage = 0;
};

/// A transient or imported buffer.
struct BufferDesc {
    VkDeviceSize size = 0;
    /// As for ImageDesc::usage.
    VkBufferUsageFlags usage = 0;
};

/// A synchronisation state: the stages and accesses of the last (or next) use and, for
/// images, the layout.
struct ResourceState {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

/// An image the graph does not own. `initial` is how it arrives (for an acquired swapchain
/// image: {COLOR_ATTACHMENT_OUTPUT, NONE, UNDEFINED}, the stage its semaphore waits at);
/// `final` is how the graph must leave it (a final barrier takes it there).
struct ImportedImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    ImageDesc desc;
    ResourceState initial;
    ResourceState final;
};

/// A buffer the graph does not own; layouts in the states are ignored.
struct ImportedBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    BufferDesc desc;
    ResourceState initial;
    ResourceState final;
};

/// What a transient needs from device memory. Comes from CompileOptions' callbacks: a mock
/// in tests, vkGetDeviceImageMemoryRequirements in the executor.
struct MemoryRequirements {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    uint32_t memory_type_bits = ~0u;
};

/// True for formats with a depth aspect.
bool is_depth_format(VkFormat format);
/// True for formats with a stencil aspect.
bool has_stencil(VkFormat format);
/// The aspects a whole-image barrier covers: depth (and stencil) or colour.
VkImageAspectFlags aspect_of(VkFormat format);
/// Bytes per texel of common formats, 0 when unknown (used only for size estimates).
uint32_t texel_bytes(VkFormat format);

} // namespace kmr::graph
