#include "komorebi/vk/transfer.hpp"

#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"

#include <algorithm>
#include <cstring>

namespace kmr::vk {

namespace {

Buffer staging(const Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* name) {
    return Buffer(ctx, {bytes, usage, true, name});
}

VkBufferImageCopy whole_mip0(const Image& image) {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect_of(image.desc().format), 0, 0, 1};
    region.imageExtent = {image.desc().width, image.desc().height, 1};
    return region;
}

VkDeviceSize image_bytes(const Image& image) {
    return VkDeviceSize(image.desc().width) * image.desc().height * texel_size(image.desc().format);
}

} // namespace

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, ImageState from, ImageState to,
                   uint32_t mip_levels) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = from.stage;
    barrier.srcAccessMask = from.access;
    barrier.dstStageMask = to.stage;
    barrier.dstAccessMask = to.access;
    barrier.oldLayout = from.layout;
    barrier.newLayout = to.layout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, 0, mip_levels, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

StagedCopy stage_buffer(const Context& ctx, const Buffer& dst, const void* data, VkDeviceSize bytes,
                        VkDeviceSize offset) {
    StagedCopy out{staging(ctx, std::max<VkDeviceSize>(bytes, 1), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "staging.upload"),
                   {}};
    if (bytes) std::memcpy(out.staging.mapped(), data, bytes);
    out.record = [from = out.staging.handle(), to = dst.handle(), bytes, offset](VkCommandBuffer cmd) {
        if (bytes == 0) return;
        VkBufferCopy copy{0, offset, bytes};
        vkCmdCopyBuffer(cmd, from, to, 1, &copy);
        // Make the copy visible to every later reader.
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
    };
    return out;
}

StagedCopy stage_image_levels(const Context& ctx, const Image& dst, const std::vector<const void*>& levels,
                              ImageState after) {
    const ImageDesc& d = dst.desc();
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize bytes = 0;
    for (uint32_t m = 0; m < levels.size() && m < d.mip_levels; ++m) {
        const uint32_t w = std::max(1u, d.width >> m), h = std::max(1u, d.height >> m);
        VkBufferImageCopy region{};
        region.bufferOffset = bytes;
        region.imageSubresource = {aspect_of(d.format), m, 0, 1};
        region.imageExtent = {w, h, 1};
        regions.push_back(region);
        bytes += VkDeviceSize(w) * h * texel_size(d.format);
    }
    StagedCopy out{staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "staging.upload"), {}};
    for (size_t m = 0; m < regions.size(); ++m) {
        const VkExtent3D e = regions[m].imageExtent;
        std::memcpy(static_cast<uint8_t*>(out.staging.mapped()) + regions[m].bufferOffset, levels[m],
                    VkDeviceSize(e.width) * e.height * texel_size(d.format));
    }
    out.record = [from = out.staging.handle(), to = dst.handle(), aspect = aspect_of(d.format), mips = d.mip_levels,
                  regions, after](VkCommandBuffer cmd) {
        const ImageState transfer_dst{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT};
        image_barrier(cmd, to, aspect, {}, transfer_dst, mips);
        vkCmdCopyBufferToImage(cmd, from, to, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               static_cast<uint32_t>(regions.size()), regions.data());
        image_barrier(cmd, to, aspect, transfer_dst, after, mips);
    };
    return out;
}

void upload_buffer(const Context& ctx, const Buffer& dst, const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (bytes == 0) return;
    const StagedCopy copy = stage_buffer(ctx, dst, data, bytes, offset);
    ctx.submit_and_wait(copy.record);
}

void upload_image(const Context& ctx, const Image& dst, const void* texels, ImageState after) {
    upload_image_levels(ctx, dst, {texels}, after);
}

void upload_image_levels(const Context& ctx, const Image& dst, const std::vector<const void*>& levels,
                         ImageState after) {
    const StagedCopy copy = stage_image_levels(ctx, dst, levels, after);
    ctx.submit_and_wait(copy.record);
}

std::vector<uint8_t> download_image(const Context& ctx, const Image& src, ImageState before) {
    const VkDeviceSize bytes = image_bytes(src);
    Buffer stage = staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "staging.readback");
    const VkImageAspectFlags aspect = aspect_of(src.desc().format);
    const ImageState transfer_src{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                  VK_ACCESS_2_TRANSFER_READ_BIT};
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        image_barrier(cmd, src.handle(), aspect, before, transfer_src, src.desc().mip_levels);
        VkBufferImageCopy region = whole_mip0(src);
        vkCmdCopyImageToBuffer(cmd, src.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage.handle(), 1, &region);
        // Back to the caller's layout; the next user synchronises against the copy read.
        ImageState back{before.layout, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE};
        if (back.layout == VK_IMAGE_LAYOUT_UNDEFINED) back.layout = VK_IMAGE_LAYOUT_GENERAL;
        image_barrier(cmd, src.handle(), aspect, transfer_src, back, src.desc().mip_levels);
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_HOST_READ_BIT);
    });
    const auto* p = static_cast<const uint8_t*>(stage.mapped());
    return std::vector<uint8_t>(p, p + bytes);
}

std::vector<uint8_t> download_buffer(const Context& ctx, const Buffer& src, VkDeviceSize bytes,
                                     VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access) {
    Buffer stage = staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "staging.readback");
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        memory_barrier(cmd, src_stage, src_access, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferCopy copy{0, 0, bytes};
        vkCmdCopyBuffer(cmd, src.handle(), stage.handle(), 1, &copy);
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_HOST_READ_BIT);
    });
    const auto* p = static_cast<const uint8_t*>(stage.mapped());
    return std::vector<uint8_t>(p, p + bytes);
}

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = src_stage;
    barrier.srcAccessMask = src_access;
    barrier.dstStageMask = dst_stage;
    barrier.dstAccessMask = dst_access;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace kmr::vk
