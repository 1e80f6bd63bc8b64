// PassContext: resolves a pass's declared handles to the Vulkan objects behind them.

#include "komorebi/graph/pass_context.hpp"

#include "komorebi/graph/error.hpp"

namespace kmr::graph {

const AccessDecl& PassContext::declared(uint32_t resource, ResourceType type) const {
    const CompiledPass& pass = graph_.passes[pass_];
    for (const AccessDecl& a : pass.accesses)
        if (a.resource == resource && graph_.resources[resource].decl.type == type) return a;
    std::string name =
        resource < graph_.resources.size() ? graph_.resources[resource].decl.name : "#" + std::to_string(resource);
    throw GraphError("pass '" + pass.name + "' resolves '" + name + "', which its setup did not declare", pass.name,
                     name);
}

VkImage PassContext::image(ImageHandle handle) const {
    declared(handle.index, ResourceType::Image);
    return physical_.images.at(handle.index);
}

VkImageView PassContext::view(ImageHandle handle) const {
    declared(handle.index, ResourceType::Image);
    return physical_.views.at(handle.index);
}

VkBuffer PassContext::buffer(BufferHandle handle) const {
    declared(handle.index, ResourceType::Buffer);
    return physical_.buffers.at(handle.index);
}

const ImageDesc& PassContext::desc(ImageHandle handle) const {
    declared(handle.index, ResourceType::Image);
    return graph_.resources[handle.index].decl.image;
}

VkExtent2D PassContext::extent(ImageHandle handle) const {
    const ImageDesc& d = desc(handle);
    return {d.width, d.height};
}

VkDeviceSize PassContext::size(BufferHandle handle) const {
    declared(handle.index, ResourceType::Buffer);
    return graph_.resources[handle.index].decl.buffer.size;
}

VkImageLayout PassContext::layout(ImageHandle handle) const {
    const AccessDecl& a = declared(handle.index, ResourceType::Image);
    return layout_for(a.access, graph_.resources[handle.index].decl.image.format);
}

VkRenderingAttachmentInfo PassContext::attachment(ImageHandle handle, VkClearValue clear) const {
    const AccessDecl& a = declared(handle.index, ResourceType::Image);
    VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    info.imageView = view(handle);
    info.imageLayout = layout(handle);
    const bool read_only = a.access == Access::DepthRead;
    info.loadOp = read_only || a.load == LoadOp::Load ? VK_ATTACHMENT_LOAD_OP_LOAD
                  : a.load == LoadOp::Clear           ? VK_ATTACHMENT_LOAD_OP_CLEAR
                                                      : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    info.storeOp = read_only ? VK_ATTACHMENT_STORE_OP_NONE : VK_ATTACHMENT_STORE_OP_STORE;
    info.clearValue = clear;
    return info;
}

} // namespace kmr::graph
