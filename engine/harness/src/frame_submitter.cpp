#include "komorebi/harness/frame_submitter.hpp"

#include "komorebi/vk/check.hpp"

#include <chrono>

namespace kmr {

FrameSubmitter::FrameSubmitter(const vk::Context& ctx) : ctx_(ctx) {
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = ctx.queue_family();
    VkCommandPool p = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateCommandPool(ctx.device(), &pool_info, nullptr, &p));
    pool_ = vk::UniqueCommandPool(ctx.device(), p);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = p;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    KMR_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd_));
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence f = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateFence(ctx.device(), &fence_info, nullptr, &f));
    fence_ = vk::UniqueFence(ctx.device(), f);
}

VkCommandBuffer FrameSubmitter::begin() {
    KMR_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    KMR_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    return cmd_;
}

double FrameSubmitter::submit_and_wait() {
    KMR_VK_CHECK(vkEndCommandBuffer(cmd_));
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = cmd_;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    VkFence f = fence_.get();
    KMR_VK_CHECK(vkResetFences(ctx_.device(), 1, &f));
    const auto start = std::chrono::steady_clock::now();
    KMR_VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, f));
    KMR_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX));
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace kmr
