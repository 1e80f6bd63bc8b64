#include "komorebi/vk/swapchain.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

#include <algorithm>

namespace kmr::vk {

namespace {

VkSurfaceFormatKHR choose_format(VkPhysicalDevice pd, VkSurfaceKHR surface) {
    uint32_t n = 0;
    KMR_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    KMR_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data()));
    if (formats.empty()) throw RuntimeError("the window surface offers no formats");
    for (const auto& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            return f;
    return formats.front();
}

} // namespace

Swapchain::Swapchain(const Context& ctx, std::function<VkExtent2D()> framebuffer_size)
    : ctx_(ctx), framebuffer_size_(std::move(framebuffer_size)) {
    if (ctx.surface() == VK_NULL_HANDLE) throw RuntimeError("Swapchain needs a Context created with a surface");
    VkDevice device = ctx.device();
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = ctx.queue_family();
    VkCommandPool p = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateCommandPool(device, &pool, nullptr, &p));
    pool_ = UniqueCommandPool(device, p);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = p;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = kFramesInFlight;
    KMR_VK_CHECK(vkAllocateCommandBuffers(device, &alloc, cmds_));
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateSemaphore(device, &si, nullptr, &s));
        acquired_[i] = UniqueSemaphore(device, s);
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence f = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateFence(device, &fi, nullptr, &f));
        in_flight_[i] = UniqueFence(device, f);
    }
    create();
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(ctx_.device());
}

void Swapchain::destroy_images() {
    views_.clear();
    render_done_.clear();
    images_.clear();
}

void Swapchain::create() {
    VkDevice device = ctx_.device();
    vkDeviceWaitIdle(device); // old images may still be presented or rendered to
    VkSurfaceCapabilitiesKHR caps;
    KMR_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), ctx_.surface(), &caps));
    VkExtent2D wanted = framebuffer_size_();
    if (caps.currentExtent.width != UINT32_MAX) wanted = caps.currentExtent;
    wanted.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    wanted.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    if (wanted.width == 0 || wanted.height == 0) {
        needs_recreate_ = true; // minimised: try again when it has a size
        return;
    }
    const VkSurfaceFormatKHR format = choose_format(ctx_.physical_device(), ctx_.surface());
    uint32_t count = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = ctx_.surface();
    info.minImageCount = count;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = wanted;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR; // always supported
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_.get();
    VkSwapchainKHR handle = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &handle));
    destroy_images();
    swapchain_ = UniqueSwapchain(device, handle);
    format_ = format.format;
    extent_ = wanted;

    uint32_t n = 0;
    KMR_VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &n, nullptr));
    images_.resize(n);
    KMR_VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &n, images_.data()));
    for (uint32_t i = 0; i < n; ++i) {
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = images_[i];
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = format_;
        vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateImageView(device, &vi, nullptr, &view));
        views_.emplace_back(device, view);
        VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateSemaphore(device, &si, nullptr, &s));
        render_done_.emplace_back(device, s);
        ctx_.set_name(VK_OBJECT_TYPE_IMAGE, (uint64_t)images_[i], "swapchain" + std::to_string(i));
    }
    needs_recreate_ = false;
    ++generation_;
}

std::optional<Swapchain::Frame> Swapchain::acquire() {
    if (needs_recreate_) {
        create();
        if (needs_recreate_) return std::nullopt; // still minimised
    }
    VkDevice device = ctx_.device();
    VkFence fence = in_flight_[slot_].get();
    KMR_VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    uint32_t index = 0;
    VkResult r =
        vkAcquireNextImageKHR(device, swapchain_.get(), UINT64_MAX, acquired_[slot_].get(), VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        needs_recreate_ = true;
        return std::nullopt;
    }
    KMR_VK_CHECK(r); // VK_SUBOPTIMAL_KHR still delivers an image; present() recreates
    KMR_VK_CHECK(vkResetFences(device, 1, &fence));
    VkCommandBuffer cmd = cmds_[slot_];
    KMR_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    KMR_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return Frame{index, images_[index], views_[index].get(), extent_, format_, cmd, slot_};
}

void Swapchain::present(const Frame& frame) {
    KMR_VK_CHECK(vkEndCommandBuffer(frame.cmd));
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired_[frame.slot].get();
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = render_done_[frame.image_index].get();
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = frame.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    KMR_VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, in_flight_[frame.slot].get()));

    VkSemaphore done = render_done_[frame.image_index].get();
    VkSwapchainKHR sc = swapchain_.get();
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &done;
    present.swapchainCount = 1;
    present.pSwapchains = &sc;
    present.pImageIndices = &frame.image_index;
    VkResult r = vkQueuePresentKHR(ctx_.queue(), &present);
    const VkExtent2D size = framebuffer_size_();
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR || size.width != extent_.width ||
        size.height != extent_.height)
        needs_recreate_ = true;
    else
        KMR_VK_CHECK(r);
    slot_ = (slot_ + 1) % kFramesInFlight;
}

} // namespace kmr::vk
