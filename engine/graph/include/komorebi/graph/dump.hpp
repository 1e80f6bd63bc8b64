#pragma once
// The compiled graph shown as text (passes in order with their barriers, culled passes,
// resources with lifetimes and aliasing) and as Graphviz DOT, plus the Vulkan flag names
// both use ("COMPUTE_SHADER|FRAGMENT_SHADER", "SHADER_READ_ONLY_OPTIMAL").

#include "komorebi/graph/compiled.hpp"

#include <string>

namespace kmr::graph {

/// The whole compiled graph, for logs and tests:
///   std::cout << to_text(graph.compile());
std::string to_text(const CompiledGraph& graph);
/// A Graphviz digraph: box per pass (culled ones grey and dashed), ellipse per resource
/// version, edges labelled with the access. `dot -Tsvg graph.dot -o graph.svg`.
std::string to_dot(const CompiledGraph& graph);

/// "'hdr' COLOR_ATTACHMENT_OUTPUT:COLOR_ATTACHMENT_WRITE COLOR_ATTACHMENT_OPTIMAL ->
///  FRAGMENT_SHADER:SHADER_SAMPLED_READ SHADER_READ_ONLY_OPTIMAL"
std::string to_string(const CompiledGraph& graph, const ImageBarrier& barrier);
/// "'counts' COMPUTE_SHADER:SHADER_STORAGE_WRITE -> DRAW_INDIRECT:INDIRECT_COMMAND_READ"
std::string to_string(const CompiledGraph& graph, const BufferBarrier& barrier);
/// "memory ALL_COMMANDS:MEMORY_READ|MEMORY_WRITE -> ALL_COMMANDS:MEMORY_READ|MEMORY_WRITE"
std::string to_string(const GlobalBarrier& barrier);
/// One line per barrier, in the order they are recorded.
std::string to_string(const CompiledGraph& graph, const Barriers& barriers);

/// Stage bits without VK_PIPELINE_STAGE_2_ and _BIT, joined by '|'; "NONE" for 0.
std::string stage_names(VkPipelineStageFlags2 stages);
/// Access bits without VK_ACCESS_2_ and _BIT, joined by '|'; "NONE" for 0.
std::string access_names(VkAccessFlags2 access);
/// Layout without VK_IMAGE_LAYOUT_ ("GENERAL"); the number if unknown.
std::string layout_name(VkImageLayout layout);
/// Format without VK_FORMAT_ ("R16G16B16A16_SFLOAT"); the number if unknown.
std::string format_name(VkFormat format);
/// Image usage bits ("SAMPLED|STORAGE"); "NONE" for 0.
std::string image_usage_names(VkImageUsageFlags usage);
/// Buffer usage bits ("STORAGE_BUFFER|TRANSFER_DST"); "NONE" for 0.
std::string buffer_usage_names(VkBufferUsageFlags usage);

} // namespace kmr::graph
