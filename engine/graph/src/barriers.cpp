// The barriers step: a pure function of the compiled order and the declared accesses.
//
// Every resource carries a small sync state through the frame: its layout, its last write
// (stages and access), the stages that read it since, and the (stage, access) pairs that
// write is already visible to. Each pass's use of a resource then needs:
//   - a layout change: an image barrier from (last write | reads since) to the use;
//   - a write after reads: an execution dependency only (src access NONE), since the
//     earlier write is already ordered before those reads;
//   - a write after a write: a memory dependency from that write;
//   - a read after a write, not yet visible to this stage and access: a memory dependency;
//   - a read after reads in the same layout: nothing.
// A transient starts UNDEFINED. Its first use waits for whatever used its memory before:
// every earlier member of its aliasing block (all are bound at offset 0, so a member larger
// than the one before it also overlaps the ones before that), or for the block's first
// member every member in the previous frame (cached transients are reused frame after
// frame, and submissions on one queue may overlap). Imported resources start in their declared
// initial state and end with a barrier to their declared final state.

#include "steps.hpp"

#include <map>
#include <optional>

namespace kmr::graph::steps {

namespace {

struct Track {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool has_write = false;
    VkPipelineStageFlags2 write_stages = 0;
    VkAccessFlags2 write_access = 0;
    VkPipelineStageFlags2 read_stages = 0;
    std::vector<std::pair<VkPipelineStageFlags2, VkAccessFlags2>> visible;
    bool touched = false;
};

struct Use {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
};

struct Sync {
    VkPipelineStageFlags2 src_stages, dst_stages;
    VkAccessFlags2 src_access, dst_access;
    VkImageLayout old_layout, new_layout;
};

bool covered(const Track& t, const Use& u) {
    for (auto [stages, access] : t.visible)
        if ((u.stages & ~stages) == 0 && (u.access & ~access) == 0) return true;
    return false;
}

// Advances `t` by one use and returns the barrier it needs, if any.
std::optional<Sync> apply(Track& t, const Use& u, bool image) {
    const VkAccessFlags2 writes = u.access & write_access_mask();
    std::optional<Sync> sync;
    t.touched = true;
    if (image && t.layout != u.layout) {
        sync = Sync{
            t.write_stages | t.read_stages, u.stages, t.has_write ? t.write_access : 0, u.access, t.layout, u.layout};
        t.layout = u.layout;
        // The transition itself is a write, ordered before u.stages and visible to u.access.
        t.has_write = true;
        t.write_stages = u.stages;
        t.write_access = u.writes ? writes : 0;
        t.read_stages = u.writes ? 0 : u.stages;
        t.visible.clear();
        if (!u.writes) t.visible.emplace_back(u.stages, u.access);
        return sync;
    }
    if (u.writes) {
        if (t.read_stages)
            sync = Sync{t.read_stages, u.stages, 0, u.access, u.layout, u.layout};
        else if (t.has_write)
            sync = Sync{t.write_stages, u.stages, t.write_access, u.access, u.layout, u.layout};
        t.has_write = true;
        t.write_stages = u.stages;
        t.write_access = writes;
        t.read_stages = 0;
        t.visible.clear();
        return sync;
    }
    if ((u.stages | u.access) && t.has_write && !covered(t, u)) {
        sync = Sync{t.write_stages, u.stages, t.write_access, u.access, u.layout, u.layout};
        t.visible.emplace_back(u.stages, u.access);
    }
    t.read_stages |= u.stages;
    return sync;
}

// The state a transient starts in when the `previous` resources used its memory before it:
// their writes and reads, all treated as writes it must wait for.
Track after_alias(const std::vector<const Track*>& previous) {
    Track t;
    for (const Track* p : previous) {
        t.has_write = t.has_write || p->touched;
        t.write_stages |= p->write_stages | p->read_stages;
        if (p->has_write) t.write_access |= p->write_access;
    }
    return t;
}

Track initial_track(const ResourceDecl& r) {
    Track t;
    if (!r.imported) return t;
    t.layout = r.type == ResourceType::Image ? r.initial.layout : VK_IMAGE_LAYOUT_UNDEFINED;
    const VkAccessFlags2 writes = r.initial.access & write_access_mask();
    if (writes || (r.initial.access == 0 && r.initial.stages != 0)) {
        // A write, or a semaphore wait at these stages: later uses wait for them.
        t.has_write = true;
        t.write_stages = r.initial.stages;
        t.write_access = writes;
    } else if (r.initial.stages) {
        t.read_stages = r.initial.stages;
        t.visible.emplace_back(r.initial.stages, r.initial.access);
    }
    return t;
}

void emit(Barriers& out, const CompiledResource& r, uint32_t index, const Sync& s) {
    if (r.decl.type == ResourceType::Image) {
        Subresource range{aspect_of(r.decl.image.format), 0, r.decl.image.mip_levels};
        out.images.push_back(
            {index, s.src_stages, s.src_access, s.old_layout, s.dst_stages, s.dst_access, s.new_layout, range});
    } else {
        out.buffers.push_back({index, s.src_stages, s.src_access, s.dst_stages, s.dst_access});
    }
}

// One sweep over the frame. `previous_frame[r]`, when set, is the state of the memory a
// block's first member inherits from the end of the previous frame. Returns final tracks.
std::vector<Track> sweep(CompiledGraph& graph, const std::vector<std::optional<Track>>& previous_frame) {
    const size_t n = graph.resources.size();
    std::vector<Track> tracks(n);
    for (size_t r = 0; r < n; ++r)
        tracks[r] = initial_track(graph.resources[r].decl);

    // The members of the same block used before each transient (in lifetime order).
    std::vector<std::vector<uint32_t>> alias_previous(n);
    for (const MemoryBlock& block : graph.blocks)
        for (size_t i = 1; i < block.resources.size(); ++i)
            alias_previous[block.resources[i]].assign(block.resources.begin(), block.resources.begin() + i);

    for (uint32_t p : graph.order) {
        CompiledPass& pass = graph.passes[p];
        pass.barriers = {};
        // Merge this pass's uses per resource, in order of first declaration.
        std::vector<uint32_t> seen;
        std::map<uint32_t, Use> uses;
        for (const AccessDecl& a : pass.accesses) {
            const CompiledResource& r = graph.resources[a.resource];
            const AccessInfo& info = access_info(a.access);
            auto [it, inserted] = uses.try_emplace(a.resource);
            if (inserted) seen.push_back(a.resource);
            Use& u = it->second;
            u.stages |= info.stages;
            u.access |= info.access;
            u.writes |= info.writes;
            if (r.decl.type == ResourceType::Image) u.layout = layout_for(a.access, r.decl.image.format);
        }
        for (uint32_t index : seen) {
            const CompiledResource& r = graph.resources[index];
            Track& t = tracks[index];
            if (!t.touched && !r.decl.imported) {
                if (!alias_previous[index].empty()) {
                    std::vector<const Track*> previous;
                    for (uint32_t other : alias_previous[index])
                        previous.push_back(&tracks[other]);
                    t = after_alias(previous);
                } else if (previous_frame[index])
                    t = *previous_frame[index];
            }
            if (auto sync = apply(t, uses[index], r.decl.type == ResourceType::Image))
                emit(pass.barriers, r, index, *sync);
        }
    }

    graph.final_barriers = {};
    for (uint32_t index = 0; index < n; ++index) {
        const CompiledResource& r = graph.resources[index];
        if (!r.decl.imported) continue;
        Track& t = tracks[index];
        const bool image = r.decl.type == ResourceType::Image;
        if (!t.touched && (!image || t.layout == r.decl.final.layout)) continue;
        Use u{r.decl.final.stages, r.decl.final.access, r.decl.final.layout,
              (r.decl.final.access & write_access_mask()) != 0};
        if (auto sync = apply(t, u, image)) emit(graph.final_barriers, r, index, *sync);
    }
    return tracks;
}

void serialize(Barriers& barriers) {
    constexpr VkPipelineStageFlags2 all = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    constexpr VkAccessFlags2 rw = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    barriers.global = {{all, rw, all, rw}};
    barriers.buffers.clear(); // the global barrier covers them
    for (ImageBarrier& b : barriers.images) {
        b.src_stages = b.dst_stages = all;
        b.src_access = b.dst_access = rw;
    }
}

} // namespace

void barriers(CompiledGraph& graph, const CompileOptions& options) {
    std::vector<std::optional<Track>> previous_frame(graph.resources.size());
    std::vector<Track> end = sweep(graph, previous_frame);
    for (const MemoryBlock& block : graph.blocks) {
        std::vector<const Track*> members;
        for (uint32_t r : block.resources)
            members.push_back(&end[r]);
        previous_frame[block.resources.front()] = after_alias(members);
    }
    sweep(graph, previous_frame);

    graph.serialized = options.serialize_everything;
    if (!options.serialize_everything) return;
    for (uint32_t p : graph.order)
        serialize(graph.passes[p].barriers);
    serialize(graph.final_barriers);
}

} // namespace kmr::graph::steps
