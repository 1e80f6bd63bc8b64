#pragma once
// The result of RenderGraph::compile(): passes in execution order with the barriers each
// needs before it, the culled passes and why, resource lifetimes, and the memory blocks
// transients share. Self-contained: the RenderGraph may be destroyed afterwards.

#include "komorebi/graph/declarations.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace kmr::graph {

/// The part of an image a barrier covers. Whole images for now (every mip, layer 0).
struct Subresource {
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t base_mip = 0;
    uint32_t mip_count = 1;
    bool operator==(const Subresource&) const = default;
};

/// One VkImageMemoryBarrier2, naming the resource by index.
struct ImageBarrier {
    uint32_t resource = 0;
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    Subresource range;
    bool operator==(const ImageBarrier&) const = default;
};

/// One VkBufferMemoryBarrier2 over the whole buffer.
struct BufferBarrier {
    uint32_t resource = 0;
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    bool operator==(const BufferBarrier&) const = default;
};

/// One VkMemoryBarrier2 (only CompileOptions::serialize_everything emits these).
struct GlobalBarrier {
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    bool operator==(const GlobalBarrier&) const = default;
};

/// The barriers recorded as one vkCmdPipelineBarrier2 before a pass (or after the last).
struct Barriers {
    std::vector<ImageBarrier> images;
    std::vector<BufferBarrier> buffers;
    std::vector<GlobalBarrier> global;
    bool empty() const { return images.empty() && buffers.empty() && global.empty(); }
};

/// A declared pass after compilation.
struct CompiledPass {
    std::string name;
    PassKind kind = PassKind::Graphics;
    std::vector<AccessDecl> accesses;
    bool side_effect = false;
    bool enabled = true;         ///< enable_if()
    std::vector<uint32_t> after; ///< explicit dependencies, pass indices
    bool culled = false;
    std::string cull_reason; ///< why it was culled ("" when it runs)
    Barriers barriers;       ///< recorded before the pass runs
    ExecuteFn execute;
};

/// A declared resource after compilation.
struct CompiledResource {
    ResourceDecl decl; ///< for transients, decl.image.usage / decl.buffer.usage are final
    /// Order positions (indices into CompiledGraph::order) of the first and last pass that
    /// uses it; -1 when no pass that runs uses it. Outputs live to the end of the frame.
    int32_t first = -1;
    int32_t last = -1;
    bool output = false;             ///< presented or marked as output
    MemoryRequirements requirements; ///< transients that are used
    int32_t block = -1;              ///< index into CompiledGraph::blocks, transients only
    bool used() const { return first >= 0; }
};

/// A piece of device memory shared by transients whose lifetimes do not overlap. Each
/// member is bound at offset 0.
struct MemoryBlock {
    ResourceType type = ResourceType::Image; ///< blocks hold images or buffers, not both
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    uint32_t memory_type_bits = ~0u;
    std::vector<uint32_t> resources; ///< in order of first use
};

/// Transient memory with and without aliasing.
struct MemoryStats {
    VkDeviceSize unaliased_bytes = 0; ///< one block per transient
    VkDeviceSize aliased_bytes = 0;   ///< sum of the block sizes
    VkDeviceSize peak_live_bytes = 0; ///< live at the busiest pass: what no placement can go under
    VkDeviceSize saved_bytes() const { return unaliased_bytes - aliased_bytes; }
};

/// How to compile.
struct CompileOptions {
    /// Memory a transient image needs; the desc carries the final usage. Unset: an
    /// estimate from texel size and mips (fine for dumps, not for allocation).
    std::function<MemoryRequirements(const ImageDesc&)> image_requirements;
    /// Memory a transient buffer needs. Unset: its size, aligned to 256.
    std::function<MemoryRequirements(const BufferDesc&)> buffer_requirements;
    /// Share memory between transients whose lifetimes do not overlap.
    bool alias = true;
    /// Debug switch for bisecting sync bugs only: a full ALL_COMMANDS MEMORY_READ|WRITE
    /// barrier before every pass, and every transition widened to ALL_COMMANDS.
    bool serialize_everything = false;
};

/// A compiled frame graph.
struct CompiledGraph {
    std::vector<CompiledPass> passes;        ///< declaration order
    std::vector<uint32_t> order;             ///< pass indices in execution order
    std::vector<CompiledResource> resources; ///< declaration order (= handle index)
    std::vector<MemoryBlock> blocks;
    MemoryStats memory;
    Barriers final_barriers;                            ///< after the last pass: imported -> final
    std::vector<std::pair<uint32_t, uint32_t>> outputs; ///< (resource, version) roots
    std::vector<std::string> dropped_outputs;           ///< outputs whose producer was disabled
    bool serialized = false;                            ///< compiled with serialize_everything

    /// Indices of the culled passes, in declaration order.
    std::vector<uint32_t> culled() const;
    /// The pass at order position `position`.
    const CompiledPass& pass_at(size_t position) const { return passes[order.at(position)]; }
    /// Declaration index of the pass named `name`; throws GraphError if there is none.
    uint32_t find_pass(const std::string& name) const;
    /// Resource index of the resource named `name`; throws GraphError if there is none.
    uint32_t find_resource(const std::string& name) const;
};

} // namespace kmr::graph
