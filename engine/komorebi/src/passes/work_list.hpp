#pragma once
// Work lists: a pass appends the texels or pixels that need a kind of work to a buffer, and
// a pass holding only that work runs over them by an indirect dispatch (a CPU driver runs
// every branch a shader holds: docs/design.md#branches-on-a-cpu-driver). The buffer starts
// with one or more heads, each a VkDispatchIndirectCommand of no groups and a count of 0,
// which the shader that appends raises.

#include "komorebi/graph/graph.hpp"

#include <cstdint>
#include <string>
#include <vulkan/vulkan.h>

namespace kmr {

/// Bytes of one head: (groups x, 1, 1, count).
constexpr VkDeviceSize kWorkListHeadBytes = 4 * sizeof(uint32_t);

/// A transfer pass `pass` that creates the buffer `buffer` of `bytes` and sets its first
/// `heads` heads to no work; returns the buffer's written version.
graph::BufferHandle add_work_lists(graph::RenderGraph& graph, std::string pass, std::string buffer, VkDeviceSize bytes,
                                   uint32_t heads);

} // namespace kmr
