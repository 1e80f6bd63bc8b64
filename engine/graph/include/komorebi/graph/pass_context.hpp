#pragma once
// What a pass's execute lambda gets: the command buffer to record into, and its declared
// handles resolved to Vulkan objects. Resolving a resource the pass did not declare throws
// GraphError, so an undeclared use (which would get no barrier) cannot slip through.

#include "komorebi/graph/compiled.hpp"
#include "komorebi/graph/handles.hpp"

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::graph {

/// Vulkan objects per resource index; filled by the executor (or a test).
struct PhysicalResources {
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    std::vector<VkBuffer> buffers;
};

class PassContext {
  public:
    PassContext(VkCommandBuffer cmd, const CompiledGraph& graph, uint32_t pass, const PhysicalResources& physical)
        : cmd_(cmd), graph_(graph), pass_(pass), physical_(physical) {}

    /// The command buffer to record into: vkCmdDispatch(ctx.cmd(), x, y, 1);
    VkCommandBuffer cmd() const { return cmd_; }
    /// This pass's name.
    const std::string& pass_name() const { return graph_.passes[pass_].name; }

    /// The VkImage behind a handle this pass declared: ctx.image(hdr)
    VkImage image(ImageHandle handle) const;
    /// A view of all its mips: ctx.view(hdr)
    VkImageView view(ImageHandle handle) const;
    /// The VkBuffer behind a handle this pass declared: ctx.buffer(counts)
    VkBuffer buffer(BufferHandle handle) const;
    /// The image's description (final usage included).
    const ImageDesc& desc(ImageHandle handle) const;
    /// Its size: VkExtent2D e = ctx.extent(hdr);
    VkExtent2D extent(ImageHandle handle) const;
    /// The buffer's size in bytes.
    VkDeviceSize size(BufferHandle handle) const;
    /// The layout the graph put the image in for this pass (what descriptors must say).
    VkImageLayout layout(ImageHandle handle) const;
    /// A dynamic-rendering attachment with the declared load op, STORE and this layout:
    ///   VkRenderingAttachmentInfo color = ctx.attachment(out, {{{0, 0, 0, 1}}});
    VkRenderingAttachmentInfo attachment(ImageHandle handle, VkClearValue clear = {}) const;

  private:
    const AccessDecl& declared(uint32_t resource, ResourceType type) const;

    VkCommandBuffer cmd_;
    const CompiledGraph& graph_;
    uint32_t pass_;
    const PhysicalResources& physical_;
};

} // namespace kmr::graph
