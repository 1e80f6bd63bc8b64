#pragma once
// Staging uploads and read-backs outside the frame (set-up, tests, file output). Each call
// submits and waits; the caller states the image's layout and the last stage and access
// that wrote or will read it, so the barriers are exact. Uploads made while frames run go
// through DeferredUploads (deferred_uploads.hpp) instead, which records the same copies into
// a frame's own command buffer.

#include "komorebi/vk/resources.hpp"

#include <cstdint>
#include <functional>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

class Context;
class Buffer;
class Image;

/// Where an image stands before or after a transfer: layout plus the pipeline stage and
/// access on the other side of the dependency.
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

/// An upload whose staging buffer is filled, and the commands that copy it to its destination
/// and make it visible (which must run while `staging` lives).
struct StagedCopy {
    Buffer staging;
    std::function<void(VkCommandBuffer)> record;
};

/// `bytes` of `data` staged for `dst` at `offset`; the copy is made visible to every later command.
StagedCopy stage_buffer(const Context& ctx, const Buffer& dst, const void* data, VkDeviceSize bytes,
                        VkDeviceSize offset = 0);
/// Every mip of `dst` staged (levels[m] holds mip m's tightly packed texels), left in `after`.
StagedCopy stage_image_levels(const Context& ctx, const Image& dst, const std::vector<const void*>& levels,
                              ImageState after);

/// Copies `bytes` into a device-local buffer at `offset` through a staging buffer.
void upload_buffer(const Context& ctx, const Buffer& dst, const void* data, VkDeviceSize bytes,
                   VkDeviceSize offset = 0);

/// Fills mip 0 of `dst` with tightly packed texels and leaves it in `after`.
void upload_image(const Context& ctx, const Image& dst, const void* texels, ImageState after);

/// Fills every mip of `dst`: levels[m] holds mip m's tightly packed texels.
void upload_image_levels(const Context& ctx, const Image& dst, const std::vector<const void*>& levels,
                         ImageState after);

/// Reads mip 0 of `src` back as tightly packed texels; the image goes from `before` to
/// TRANSFER_SRC and back to `before`'s layout.
std::vector<uint8_t> download_image(const Context& ctx, const Image& src, ImageState before);

/// Reads `bytes` of a buffer whose last writer was `src_stage`/`src_access`.
std::vector<uint8_t> download_buffer(const Context& ctx, const Buffer& src, VkDeviceSize bytes,
                                     VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access);

/// Records one global memory barrier: writes at `src` made visible to reads at `dst`.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

/// Records one image layout transition covering every mip.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, ImageState from, ImageState to,
                   uint32_t mip_levels = 1);

} // namespace kmr::vk
