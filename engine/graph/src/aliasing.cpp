// The allocate step: memory requirements of every transient that runs, and memory blocks
// shared by transients whose lifetimes [first, last] do not overlap. Placement takes the
// free block that adds the fewest bytes: one large enough (the smallest such), else the
// largest smaller one grown to fit, else a new block; every member is bound at offset 0,
// so no offset alignment arises. The bytes live at the busiest pass bound what any
// placement can reach (MemoryStats::peak_live_bytes).

#include "steps.hpp"

#include <algorithm>
#include <numeric>

namespace kmr::graph::steps {

namespace {

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
    return alignment ? (value + alignment - 1) / alignment * alignment : value;
}

MemoryRequirements estimate(const ImageDesc& desc) {
    VkDeviceSize texel = std::max<uint32_t>(texel_bytes(desc.format), 4);
    VkDeviceSize bytes = 0;
    for (uint32_t mip = 0; mip < desc.mip_levels; ++mip)
        bytes += VkDeviceSize(std::max(desc.width >> mip, 1u)) * std::max(desc.height >> mip, 1u) * texel;
    return {align_up(bytes, 65536), 65536, ~0u};
}

MemoryRequirements estimate(const BufferDesc& desc) {
    return {align_up(desc.size, 256), 256, ~0u};
}

bool overlaps(const CompiledResource& a, const CompiledResource& b) {
    return !(a.last < b.first || b.last < a.first);
}

bool fits(const CompiledGraph& graph, const MemoryBlock& block, const CompiledResource& r) {
    if (block.type != r.decl.type || !(block.memory_type_bits & r.requirements.memory_type_bits)) return false;
    return std::none_of(block.resources.begin(), block.resources.end(),
                        [&](uint32_t other) { return overlaps(graph.resources[other], r); });
}

} // namespace

void allocate(CompiledGraph& graph, const CompileOptions& options) {
    std::vector<uint32_t> transients;
    for (uint32_t i = 0; i < graph.resources.size(); ++i) {
        CompiledResource& r = graph.resources[i];
        if (r.decl.imported || !r.used()) continue;
        if (r.decl.type == ResourceType::Image)
            r.requirements =
                options.image_requirements ? options.image_requirements(r.decl.image) : estimate(r.decl.image);
        else
            r.requirements =
                options.buffer_requirements ? options.buffer_requirements(r.decl.buffer) : estimate(r.decl.buffer);
        graph.memory.unaliased_bytes += r.requirements.size;
        transients.push_back(i);
    }
    // Place in order of first use (ties by declaration), so blocks are reused front to back.
    std::stable_sort(transients.begin(), transients.end(),
                     [&](uint32_t a, uint32_t b) { return graph.resources[a].first < graph.resources[b].first; });

    graph.blocks.clear();
    for (uint32_t index : transients) {
        CompiledResource& r = graph.resources[index];
        int32_t chosen = -1;
        if (options.alias) {
            // The free block that adds the fewest bytes (0 for one large enough; the smallest
            // such wastes least), ties to the earliest.
            VkDeviceSize best_added = r.requirements.size, best_size = 0;
            for (size_t b = 0; b < graph.blocks.size(); ++b) {
                const MemoryBlock& block = graph.blocks[b];
                if (!fits(graph, block, r)) continue;
                const VkDeviceSize added = block.size >= r.requirements.size ? 0 : r.requirements.size - block.size;
                const bool better =
                    chosen < 0 ? added < best_added
                               : added < best_added || (added == 0 && best_added == 0 && block.size < best_size);
                if (better) chosen = int32_t(b), best_added = added, best_size = block.size;
            }
            if (chosen >= 0) {
                MemoryBlock& grown = graph.blocks[size_t(chosen)];
                grown.size = std::max(grown.size, r.requirements.size);
            }
        }
        if (chosen < 0) {
            MemoryBlock block;
            block.type = r.decl.type;
            block.size = r.requirements.size;
            graph.blocks.push_back(block);
            chosen = int32_t(graph.blocks.size() - 1);
        }
        MemoryBlock& block = graph.blocks[size_t(chosen)];
        block.alignment = std::max(block.alignment, r.requirements.alignment);
        block.memory_type_bits &= r.requirements.memory_type_bits;
        block.resources.push_back(index);
        r.block = chosen;
    }
    graph.memory.aliased_bytes = std::accumulate(graph.blocks.begin(), graph.blocks.end(), VkDeviceSize(0),
                                                 [](VkDeviceSize sum, const MemoryBlock& b) { return sum + b.size; });
    // Bytes live at each pass: +size where a transient starts, -size after it ends.
    std::vector<std::pair<int32_t, int64_t>> events;
    for (uint32_t index : transients) {
        const CompiledResource& r = graph.resources[index];
        events.push_back({r.first, int64_t(r.requirements.size)});
        events.push_back({r.last + 1, -int64_t(r.requirements.size)});
    }
    std::sort(events.begin(), events.end()); // at one position the ends (negative) come first
    int64_t live = 0;
    for (const auto& [position, delta] : events)
        graph.memory.peak_live_bytes = std::max(graph.memory.peak_live_bytes, VkDeviceSize(live += delta));
}

} // namespace kmr::graph::steps
