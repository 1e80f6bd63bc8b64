#include "readback.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"

#include <cstring>

namespace kmr::walkthrough {

namespace {

bool is_bgra(VkFormat f) {
    return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM;
}

bool is_rgba8(VkFormat f) {
    return is_bgra(f) || f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_R8G8B8A8_UNORM;
}

} // namespace

void ImageReadback::add_copy(graph::RenderGraph& graph, graph::ImageHandle image, VkExtent2D extent, VkFormat format) {
    if (!is_rgba8(format)) throw RuntimeError("screenshots need an 8-bit RGBA or BGRA image");
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
    if (!buffer_.handle() || buffer_.size() < bytes) {
        vkDeviceWaitIdle(ctx_.device()); // the old buffer may still be copied into
        buffer_ = vk::Buffer(ctx_, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "walkthrough.readback"});
    }
    extent_ = extent;
    format_ = format;
    graph::ImportedBuffer imported;
    imported.buffer = buffer_.handle();
    imported.desc = {buffer_.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT};
    imported.initial = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED};
    imported.final = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED};
    graph::BufferHandle target = graph.import_buffer("readback", imported);
    struct Copy {
        graph::ImageHandle image;
        graph::BufferHandle buffer;
    };
    const Copy& copy = graph.add_pass<Copy>(
        "readback", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, Copy& d) {
            d.image = b.transfer_src(image);
            d.buffer = b.transfer_dst(target);
        },
        [extent](const Copy& d, graph::PassContext& c) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {extent.width, extent.height, 1};
            vkCmdCopyImageToBuffer(c.cmd(), c.image(d.image), c.layout(d.image), c.buffer(d.buffer), 1, &region);
        });
    graph.mark_output(copy.buffer);
}

std::vector<uint8_t> ImageReadback::rgba() const {
    const size_t n = size_t(extent_.width) * extent_.height;
    std::vector<uint8_t> out(n * 4);
    std::memcpy(out.data(), buffer_.mapped(), out.size());
    for (size_t i = 0; i < n; ++i) {
        if (is_bgra(format_)) std::swap(out[4 * i], out[4 * i + 2]);
        out[4 * i + 3] = 255;
    }
    return out;
}

} // namespace kmr::walkthrough
