#pragma once
// One command buffer recorded, submitted and waited for, frame after frame: the loop of
// headless runs, tests and benchmarks (an engine keeps several frames in flight instead).
//
//   FrameSubmitter frames(ctx);
//   VkCommandBuffer cmd = frames.begin();  ... record ...
//   double ms = frames.submit_and_wait(); // submit to fence, CPU clock

#include "komorebi/vk/context.hpp"
#include "komorebi/vk/unique.hpp"

#include <vulkan/vulkan.h>

namespace kmr {

class FrameSubmitter {
  public:
    explicit FrameSubmitter(const vk::Context& ctx);
    /// Resets the command buffer and begins it (one-time submit).
    VkCommandBuffer begin();
    /// Ends the command buffer, submits it and waits for its fence. Returns the
    /// milliseconds from submit to fence.
    double submit_and_wait();
    VkCommandBuffer cmd() const { return cmd_; }

  private:
    const vk::Context& ctx_;
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::UniqueFence fence_;
};

} // namespace kmr
