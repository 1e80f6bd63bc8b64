#pragma once
// A swapchain for the Context's surface, recreated when the window is resized or the
// surface reports VK_ERROR_OUT_OF_DATE_KHR / VK_SUBOPTIMAL_KHR. Frames in flight each own
// their acquire and present semaphores and a fence.
//
//   Swapchain swapchain(ctx, [&] { return window.framebuffer_size(); });
//   while (running) {
//       auto frame = swapchain.acquire();          // nullopt: minimised or recreated, skip
//       if (!frame) continue;
//       record into frame->cmd, render to frame->image ...
//       swapchain.present(*frame);
//   }

#include "komorebi/vk/unique.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

class Context;

using UniqueSwapchain = Unique<VkSwapchainKHR, vkDestroySwapchainKHR>;

class Swapchain {
  public:
    static constexpr uint32_t kFramesInFlight = 2;

    /// One acquired image and the per-frame objects to render it with. `cmd` is reset and
    /// recording when acquire() returns; present() ends and submits it.
    struct Frame {
        uint32_t image_index = 0;
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkExtent2D extent{};
        VkFormat format = VK_FORMAT_UNDEFINED;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        uint32_t slot = 0;
    };

    /// `framebuffer_size` returns the window's current size in pixels (0 x 0 = minimised).
    Swapchain(const Context& ctx, std::function<VkExtent2D()> framebuffer_size);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    /// Waits for the slot's previous frame, acquires the next image and begins its command
    /// buffer. Returns nullopt when the window is minimised or the swapchain had to be
    /// recreated (the caller simply tries again next iteration).
    std::optional<Frame> acquire();
    /// Ends and submits frame.cmd (waiting on the acquire at colour output) and presents;
    /// recreates the swapchain when presentation reports it out of date or suboptimal.
    void present(const Frame& frame);

    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    /// How many times the swapchain was (re)created.
    uint32_t generation() const { return generation_; }

  private:
    void create();
    void destroy_images();

    const Context& ctx_;
    std::function<VkExtent2D()> framebuffer_size_;
    UniqueSwapchain swapchain_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<UniqueImageView> views_;
    std::vector<UniqueSemaphore> render_done_; // per image: presentation waits on it
    UniqueCommandPool pool_;
    VkCommandBuffer cmds_[kFramesInFlight] = {};
    UniqueSemaphore acquired_[kFramesInFlight];
    UniqueFence in_flight_[kFramesInFlight];
    uint32_t slot_ = 0;
    uint32_t generation_ = 0;
    bool needs_recreate_ = false;
};

} // namespace kmr::vk
