#include "passes/copy_pass.hpp"

namespace kmr {

void copy_image(graph::PassContext& c, graph::ImageHandle from, graph::ImageHandle to, VkExtent2D extent) {
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = region.srcSubresource;
    region.extent = {extent.width, extent.height, 1};
    vkCmdCopyImage(c.cmd(), c.image(from), c.layout(from), c.image(to), c.layout(to), 1, &region);
}

graph::ImageHandle add_copy_pass(graph::RenderGraph& graph, std::string name, graph::ImageHandle from,
                                 graph::ImageHandle to, VkExtent2D extent) {
    struct CopyData {
        graph::ImageHandle from, to;
    };
    return graph
        .add_pass<CopyData>(
            std::move(name), graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, CopyData& d) {
                d.from = b.transfer_src(from);
                d.to = b.transfer_dst(to);
            },
            [extent](const CopyData& d, graph::PassContext& c) { copy_image(c, d.from, d.to, extent); })
        .to;
}

} // namespace kmr
