#pragma once
// A colour image copied to host memory through the render graph (a "readback" transfer
// pass into a persistently mapped buffer), for screenshots and the headless PNG
// sequence. Read the pixels once the frame has finished on the GPU.

#include "komorebi/graph/graph.hpp"
#include "komorebi/vk/resources.hpp"

#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::walkthrough {

class ImageReadback {
  public:
    explicit ImageReadback(const vk::Context& ctx) : ctx_(ctx) {}

    /// Adds the copy of `image` (8-bit RGBA or BGRA, `extent`) after its last writer; the
    /// image keeps its version (presenting it afterwards is fine). Grows the buffer when
    /// needed, waiting for the device first.
    void add_copy(graph::RenderGraph& graph, graph::ImageHandle image, VkExtent2D extent, VkFormat format);

    /// The copied pixels as tightly packed RGBA8 with alpha 255 (BGRA swizzled).
    std::vector<uint8_t> rgba() const;
    VkExtent2D extent() const { return extent_; }

  private:
    const vk::Context& ctx_;
    vk::Buffer buffer_;
    VkExtent2D extent_{};
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

} // namespace kmr::walkthrough
