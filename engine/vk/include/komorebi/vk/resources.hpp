#pragma once
// Buffers and images that own their memory. Allocation strategy (no VMA in Debian): each
// long-lived resource gets one dedicated vkAllocateMemory; the render graph allocates one
// block per aliasing group of transients and binds several images into it (see
// engine/graph). Counts stay in the tens, far below maxMemoryAllocationCount.

#include "komorebi/vk/unique.hpp"

#include <cstdint>
#include <string>
#include <vulkan/vulkan.h>

namespace kmr::vk {

class Context;

/// Device-memory allocations the module has made (through allocate_memory) and freed, over
/// the whole process: soak tests assert that `live` does not grow from frame to frame.
struct MemoryAllocationCounts {
    int64_t live = 0;        ///< allocated and not yet freed
    int64_t total = 0;       ///< every allocation so far
    uint64_t live_bytes = 0; ///< the live allocations' sizes
    uint64_t peak_bytes = 0; ///< the most live_bytes has been
};
MemoryAllocationCounts memory_allocation_counts();

/// vkAllocateMemory, counted, with `name` as its debug name. Throws kmr::RuntimeError naming
/// what was being allocated, how much, and the call's VkResult when it fails.
UniqueMemory allocate_memory(const Context& ctx, const VkMemoryAllocateInfo& info, const std::string& name);

/// How to create a Buffer.
struct BufferDesc {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    /// Host-visible, coherent and persistently mapped (staging, read-back, per-frame data).
    bool host_visible = false;
    std::string name;
};

class Buffer {
  public:
    Buffer() = default;
    Buffer(const Context& ctx, const BufferDesc& desc);
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&&) noexcept = default;

    VkBuffer handle() const { return buffer_.get(); }
    VkDeviceSize size() const { return desc_.size; }
    const BufferDesc& desc() const { return desc_; }
    /// Host pointer for host_visible buffers, nullptr otherwise.
    void* mapped() const { return mapped_; }

  private:
    BufferDesc desc_;
    VkDevice device_ = VK_NULL_HANDLE;
    UniqueMemory memory_; // declared first so the buffer is destroyed before its memory
    UniqueBuffer buffer_;
    void* mapped_ = nullptr;
};

/// How to create an Image (2D, one layer).
struct ImageDesc {
    uint32_t width = 0;
    uint32_t height = 0;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    uint32_t mip_levels = 1;
    std::string name;
};

/// Throws kmr::RuntimeError naming the image when a side exceeds the device's
/// maxImageDimension2D (Vulkan would reject it with a validation error or worse).
void check_image_extent(const Context& ctx, const ImageDesc& desc);

/// Depth formats get the depth aspect, everything else colour.
VkImageAspectFlags aspect_of(VkFormat format);
/// Bytes per texel of the formats the module uses; throws for others.
uint32_t texel_size(VkFormat format);

class Image {
  public:
    Image() = default;
    /// Creates the image with its own memory and a view of all mips.
    Image(const Context& ctx, const ImageDesc& desc);
    Image(Image&&) noexcept = default;
    Image& operator=(Image&&) noexcept = default;

    VkImage handle() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    const ImageDesc& desc() const { return desc_; }
    VkExtent2D extent() const { return {desc_.width, desc_.height}; }

  private:
    ImageDesc desc_;
    UniqueMemory memory_; // destruction runs bottom-up: view, image, then memory
    UniqueImage image_;
    UniqueImageView view_;
};

/// The one VkImageCreateInfo the module uses for 2D images (optimal tiling, exclusive);
/// the render graph queries memory requirements with the same description.
VkImageCreateInfo image_create_info(uint32_t width, uint32_t height, VkFormat format, uint32_t mip_levels,
                                    VkImageUsageFlags usage);

/// Creates a VkImage without memory (the render graph binds aliased memory to it).
UniqueImage create_image_unbound(const Context& ctx, const ImageDesc& desc);
/// A view of every mip of a 2D image.
UniqueImageView create_view(const Context& ctx, VkImage image, const ImageDesc& desc);

/// A sampler with `filter` for magnification and minification, clamped to the edge.
UniqueSampler create_clamped_sampler(const Context& ctx, VkFilter filter);

} // namespace kmr::vk
