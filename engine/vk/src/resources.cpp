#include "komorebi/vk/resources.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <unordered_map>

namespace kmr::vk {

namespace {

std::atomic<int64_t> g_live_allocations{0};
std::atomic<int64_t> g_total_allocations{0};

/// Each live allocation's size, for the byte counts (a few hundred entries at most).
struct LiveBytes {
    std::mutex mutex;
    std::unordered_map<VkDeviceMemory, VkDeviceSize> size_of;
    uint64_t live = 0, peak = 0;
};
LiveBytes& live_bytes() {
    static LiveBytes bytes;
    return bytes;
}

UniqueMemory allocate(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags flags,
                      const std::string& name) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    info.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, flags);
    return allocate_memory(ctx, info, name);
}

} // namespace

void free_memory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* allocator) {
    vkFreeMemory(device, memory, allocator);
    if (memory == VK_NULL_HANDLE) return;
    --g_live_allocations;
    LiveBytes& bytes = live_bytes();
    const std::lock_guard lock(bytes.mutex);
    if (const auto it = bytes.size_of.find(memory); it != bytes.size_of.end()) {
        bytes.live -= it->second;
        bytes.size_of.erase(it);
    }
}

MemoryAllocationCounts memory_allocation_counts() {
    LiveBytes& bytes = live_bytes();
    const std::lock_guard lock(bytes.mutex);
    return {g_live_allocations.load(), g_total_allocations.load(), bytes.live, bytes.peak};
}

UniqueMemory allocate_memory(const Context& ctx, const VkMemoryAllocateInfo& info, const std::string& name) {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (const VkResult r = vkAllocateMemory(ctx.device(), &info, nullptr, &memory); r != VK_SUCCESS) {
        char text[96];
        std::snprintf(text, sizeof text, "%.1f MiB", double(info.allocationSize) / (1024.0 * 1024.0));
        throw RuntimeError(std::string("cannot allocate ") + text + " of device memory for '" + name +
                           "': vkAllocateMemory returned " + result_name(r) + " with " +
                           std::to_string(g_live_allocations.load()) + " allocations live");
    }
    ++g_live_allocations;
    ++g_total_allocations;
    {
        LiveBytes& bytes = live_bytes();
        const std::lock_guard lock(bytes.mutex);
        bytes.size_of[memory] = info.allocationSize;
        bytes.live += info.allocationSize;
        bytes.peak = std::max(bytes.peak, bytes.live);
    }
    ctx.set_name(VK_OBJECT_TYPE_DEVICE_MEMORY, (uint64_t)memory, name);
    return UniqueMemory(ctx.device(), memory);
}
Buffer::Buffer(const Context& ctx, const BufferDesc& desc) : desc_(desc), device_(ctx.device()) {
    if (desc.size == 0) throw RuntimeError("buffer '" + desc.name + "' has size 0");
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = desc.size;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer));
    buffer_ = UniqueBuffer(device_, buffer);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer, &req);
    memory_ = allocate(ctx, req,
                       desc.host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                         : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                       desc.name);
    KMR_VK_CHECK(vkBindBufferMemory(device_, buffer, memory_.get(), 0));
    if (desc.host_visible) KMR_VK_CHECK(vkMapMemory(device_, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_));
    ctx.set_name(buffer, desc.name);
}

VkImageAspectFlags aspect_of(VkFormat format) {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
        return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

uint32_t texel_size(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
        return 1;
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R16_UNORM:
    case VK_FORMAT_D16_UNORM:
        return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
        return 4;
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32_UINT:
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
        return 16;
    default:
        throw RuntimeError("texel_size: format " + std::to_string(format) + " not in the table");
    }
}

VkImageCreateInfo image_create_info(uint32_t width, uint32_t height, VkFormat format, uint32_t mip_levels,
                                    VkImageUsageFlags usage) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = mip_levels;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    return info;
}

void check_image_extent(const Context& ctx, const ImageDesc& desc) {
    const uint32_t max = ctx.properties().limits.maxImageDimension2D;
    if (desc.width > max || desc.height > max)
        throw RuntimeError("image '" + desc.name + "' is " + std::to_string(desc.width) + "x" +
                           std::to_string(desc.height) + ", larger than the device's maximum 2D image size " +
                           std::to_string(max) + " (" + ctx.device_info().name + ")");
}

UniqueImage create_image_unbound(const Context& ctx, const ImageDesc& desc) {
    if (desc.width == 0 || desc.height == 0) throw RuntimeError("image '" + desc.name + "' has a zero extent");
    check_image_extent(ctx, desc);
    const VkImageCreateInfo info = image_create_info(desc.width, desc.height, desc.format, desc.mip_levels, desc.usage);
    VkImage image = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateImage(ctx.device(), &info, nullptr, &image));
    ctx.set_name(image, desc.name);
    return UniqueImage(ctx.device(), image);
}

UniqueImageView create_view(const Context& ctx, VkImage image, const ImageDesc& desc) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image;
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = desc.format;
    info.subresourceRange = {aspect_of(desc.format), 0, desc.mip_levels, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateImageView(ctx.device(), &info, nullptr, &view));
    ctx.set_name(VK_OBJECT_TYPE_IMAGE_VIEW, (uint64_t)view, desc.name + ".view");
    return UniqueImageView(ctx.device(), view);
}

Image::Image(const Context& ctx, const ImageDesc& desc) : desc_(desc) {
    image_ = create_image_unbound(ctx, desc);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), image_.get(), &req);
    memory_ = allocate(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, desc.name);
    KMR_VK_CHECK(vkBindImageMemory(ctx.device(), image_.get(), memory_.get(), 0));
    view_ = create_view(ctx, image_.get(), desc);
}

} // namespace kmr::vk

namespace kmr::vk {

UniqueSampler create_clamped_sampler(const Context& ctx, VkFilter filter) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = filter;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    return UniqueSampler(ctx.device(), sampler);
}

} // namespace kmr::vk
