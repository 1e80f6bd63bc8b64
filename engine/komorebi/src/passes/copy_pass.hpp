#pragma once
// Whole-image copies as render-graph passes (exports, read-backs).

#include "komorebi/graph/graph.hpp"

#include <string>
#include <vulkan/vulkan.h>

namespace kmr {

/// Records a copy of mip 0 of `from` into `to` (colour, `extent` texels), both declared by
/// the pass as transfer_src / transfer_dst.
void copy_image(graph::PassContext& c, graph::ImageHandle from, graph::ImageHandle to, VkExtent2D extent);

/// A transfer pass `name` that copies `from` into `to`; returns the written version of `to`.
///   graph.mark_output(add_copy_pass(graph, "readback", visibility, readback_image, {w, h}));
graph::ImageHandle add_copy_pass(graph::RenderGraph& graph, std::string name, graph::ImageHandle from,
                                 graph::ImageHandle to, VkExtent2D extent);

} // namespace kmr
