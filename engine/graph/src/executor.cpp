// The executor: physical transients (aliased, cached for the last graph shapes), barrier recording,
// labels and timestamps per pass, and timing read-back a few frames late without waiting.

#include "komorebi/graph/executor.hpp"

#include "komorebi/graph/dump.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"

#include <algorithm>
#include <sstream>

namespace kmr::graph {

namespace {

// The same description kmr::vk::create_image_unbound uses, so the requirements are the image's.
VkImageCreateInfo image_info(const ImageDesc& desc) {
    return vk::image_create_info(desc.width, desc.height, desc.format, desc.mip_levels, desc.usage);
}

VkBufferCreateInfo buffer_info(const BufferDesc& desc) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = desc.size;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    return info;
}

vk::ImageDesc vk_desc(const ResourceDecl& r) {
    return {r.image.width, r.image.height, r.image.format, r.image.usage, r.image.mip_levels, r.name};
}

// Everything the physical objects depend on; equal shapes can reuse them.
std::string shape_of(const CompiledGraph& graph) {
    std::ostringstream s;
    for (const CompiledResource& r : graph.resources) {
        if (r.decl.imported || r.block < 0) {
            s << "-;";
            continue;
        }
        const ResourceDecl& d = r.decl;
        s << d.name << ':' << r.block << ':';
        if (d.type == ResourceType::Image)
            s << 'i' << d.image.width << 'x' << d.image.height << 'f' << d.image.format << 'm' << d.image.mip_levels
              << 'u' << d.image.usage << ';';
        else
            s << 'b' << d.buffer.size << 'u' << d.buffer.usage << ';';
    }
    for (const MemoryBlock& b : graph.blocks)
        s << '|' << b.size << ':' << b.memory_type_bits;
    return s.str();
}

} // namespace

Executor::Executor(const vk::Context& ctx, const ExecutorOptions& options) : ctx_(ctx), options_(options) {
    if (options_.frames_in_flight == 0) options_.frames_in_flight = 1;
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if (memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) device_local_types_ |= 1u << i;

    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &families, props.data());
    const uint32_t bits = props.at(ctx.queue_family()).timestampValidBits;
    timestamp_mask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;

    for (uint32_t i = 0; i < options_.frames_in_flight; ++i) {
        VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        info.queryCount = 2 * options_.max_timed_passes;
        VkQueryPool pool = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool));
        ctx.set_name(VK_OBJECT_TYPE_QUERY_POOL, (uint64_t)pool, "graph timestamps " + std::to_string(i));
        QuerySlot slot;
        slot.pool = vk::UniqueQueryPool(ctx.device(), pool);
        slots_.push_back(std::move(slot));
    }
}

Executor::~Executor() = default;

CompileOptions Executor::compile_options() const {
    CompileOptions options;
    options.serialize_everything = options_.serialize_everything;
    VkDevice device = ctx_.device();
    const uint32_t local = device_local_types_;
    const vk::Context& ctx = ctx_;
    options.image_requirements = [device, local, &ctx](const ImageDesc& desc) {
        vk::check_image_extent(
            ctx, {desc.width, desc.height, desc.format, desc.usage, desc.mip_levels, "render-graph transient"});
        VkImageCreateInfo info = image_info(desc);
        VkDeviceImageMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
        query.pCreateInfo = &info;
        VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
        vkGetDeviceImageMemoryRequirements(device, &query, &req);
        const VkMemoryRequirements& r = req.memoryRequirements;
        return MemoryRequirements{r.size, r.alignment, r.memoryTypeBits & local};
    };
    options.buffer_requirements = [device, local](const BufferDesc& desc) {
        VkBufferCreateInfo info = buffer_info(desc);
        VkDeviceBufferMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
        query.pCreateInfo = &info;
        VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
        vkGetDeviceBufferMemoryRequirements(device, &query, &req);
        const VkMemoryRequirements& r = req.memoryRequirements;
        return MemoryRequirements{r.size, r.alignment, r.memoryTypeBits & local};
    };
    return options;
}

Executor::Transients Executor::create_transients(const CompiledGraph& graph, std::string shape) const {
    Transients t;
    t.shape = std::move(shape);
    VkDevice device = ctx_.device();
    for (size_t b = 0; b < graph.blocks.size(); ++b) {
        const MemoryBlock& block = graph.blocks[b];
        VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        info.allocationSize = block.size;
        info.memoryTypeIndex = ctx_.find_memory_type(block.memory_type_bits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        t.blocks.push_back(vk::allocate_memory(ctx_, info, "graph block " + std::to_string(b)));
    }
    const size_t n = graph.resources.size();
    t.images.resize(n);
    t.views.resize(n);
    t.buffers.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const CompiledResource& r = graph.resources[i];
        if (r.decl.imported || r.block < 0) continue;
        VkDeviceMemory memory = t.blocks[size_t(r.block)].get();
        if (r.decl.type == ResourceType::Image) {
            vk::ImageDesc desc = vk_desc(r.decl);
            t.images[i] = vk::create_image_unbound(ctx_, desc);
            KMR_VK_CHECK(vkBindImageMemory(device, t.images[i].get(), memory, 0));
            // Transfer-only images have no view (vkCreateImageView would be invalid).
            constexpr VkImageUsageFlags viewable =
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
            if (desc.usage & viewable) t.views[i] = vk::create_view(ctx_, t.images[i].get(), desc);
        } else {
            VkBufferCreateInfo info = buffer_info(r.decl.buffer);
            VkBuffer buffer = VK_NULL_HANDLE;
            KMR_VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
            t.buffers[i] = vk::UniqueBuffer(device, buffer);
            ctx_.set_name(buffer, r.decl.name);
            KMR_VK_CHECK(vkBindBufferMemory(device, buffer, memory, 0));
        }
    }
    return t;
}

void Executor::prepare_transients(const CompiledGraph& graph) {
    // Objects retired by an earlier shape change are free once their frames have finished.
    while (!retired_.empty() && retired_.front().first + options_.frames_in_flight <= frame_)
        retired_.pop_front();

    // A shape used lately keeps its transients (frames of the same queue share them in order,
    // as consecutive frames of one shape always have); a new one is created, and the shape
    // used longest ago beyond kCachedShapes retires.
    std::string shape = shape_of(graph);
    const auto same = [&](const Transients& t) {
        return t.shape == shape && t.images.size() == graph.resources.size();
    };
    const auto hit = std::find_if(cached_.begin(), cached_.end(), same);
    if (hit != cached_.end()) {
        std::rotate(cached_.begin(), hit, hit + 1);
    } else {
        cached_.push_front(create_transients(graph, std::move(shape)));
        ++rebuilds_;
        if (cached_.size() > kCachedShapes) {
            retired_.emplace_back(frame_ - 1, std::move(cached_.back()));
            cached_.pop_back();
        }
    }
    const Transients& current = cached_.front();

    const size_t n = graph.resources.size();
    physical_.images.assign(n, VK_NULL_HANDLE);
    physical_.views.assign(n, VK_NULL_HANDLE);
    physical_.buffers.assign(n, VK_NULL_HANDLE);
    for (size_t i = 0; i < n; ++i) {
        const ResourceDecl& d = graph.resources[i].decl;
        if (d.imported) {
            physical_.images[i] = d.vk_image;
            physical_.views[i] = d.vk_view;
            physical_.buffers[i] = d.vk_buffer;
        } else {
            physical_.images[i] = current.images[i].get();
            physical_.views[i] = current.views[i].get();
            physical_.buffers[i] = current.buffers[i].get();
        }
    }
}

void Executor::record_barriers(VkCommandBuffer cmd, const Barriers& barriers) const {
    if (barriers.empty()) return;
    std::vector<VkMemoryBarrier2> global;
    for (const GlobalBarrier& b : barriers.global)
        global.push_back(
            {VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, nullptr, b.src_stages, b.src_access, b.dst_stages, b.dst_access});
    std::vector<VkImageMemoryBarrier2> images;
    for (const ImageBarrier& b : barriers.images) {
        VkImageMemoryBarrier2 v{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        v.srcStageMask = b.src_stages;
        v.srcAccessMask = b.src_access;
        v.dstStageMask = b.dst_stages;
        v.dstAccessMask = b.dst_access;
        v.oldLayout = b.old_layout;
        v.newLayout = b.new_layout;
        v.srcQueueFamilyIndex = v.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        v.image = physical_.images.at(b.resource);
        v.subresourceRange = {b.range.aspect, b.range.base_mip, b.range.mip_count, 0, 1};
        images.push_back(v);
    }
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (const BufferBarrier& b : barriers.buffers) {
        VkBufferMemoryBarrier2 v{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        v.srcStageMask = b.src_stages;
        v.srcAccessMask = b.src_access;
        v.dstStageMask = b.dst_stages;
        v.dstAccessMask = b.dst_access;
        v.srcQueueFamilyIndex = v.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        v.buffer = physical_.buffers.at(b.resource);
        v.offset = 0;
        v.size = VK_WHOLE_SIZE;
        buffers.push_back(v);
    }
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = uint32_t(global.size());
    dep.pMemoryBarriers = global.data();
    dep.bufferMemoryBarrierCount = uint32_t(buffers.size());
    dep.pBufferMemoryBarriers = buffers.data();
    dep.imageMemoryBarrierCount = uint32_t(images.size());
    dep.pImageMemoryBarriers = images.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

void Executor::execute(const CompiledGraph& graph, VkCommandBuffer cmd) {
    record(graph, cmd, nullptr);
}

void Executor::execute_clocked(const CompiledGraph& graph, VkCommandBuffer& cmd, const SubmitAndBegin& split) {
    record(graph, cmd, &split);
}

void Executor::record(const CompiledGraph& graph, VkCommandBuffer& cmd, const SubmitAndBegin* split) {
    ++frame_;
    poll_timings();
    prepare_transients(graph);

    culled_.clear();
    for (uint32_t p : graph.culled())
        culled_.push_back(graph.passes[p].name);

    QuerySlot& slot = slots_[frame_ % slots_.size()];
    const uint32_t timed = uint32_t(std::min<size_t>(graph.order.size(), options_.max_timed_passes));
    if (!slot.pending) {
        // Reset on the host: from now until the GPU writes them, polls see "not ready"
        // instead of the values of the frame that used this slot before.
        vkResetQueryPool(ctx_.device(), slot.pool.get(), 0, 2 * options_.max_timed_passes);
    } else {
        // That frame has not finished (more than frames_in_flight frames queued): its
        // timings are lost, and only the GPU may reset queries it may still be writing.
        ++lost_timings_;
        vkCmdResetQueryPool(cmd, slot.pool.get(), 0, 2 * options_.max_timed_passes);
    }
    slot.frame = frame_;
    slot.pending = timed > 0;
    slot.names.clear();
    slot.culled = culled_;
    clock_timings_.clear();
    // Work recorded before the graph is not a pass's.
    if (split) (*split)(cmd);

    for (size_t pos = 0; pos < graph.order.size(); ++pos) {
        const uint32_t p = graph.order[pos];
        const CompiledPass& pass = graph.passes[p];
        ctx_.begin_label(cmd, pass.name.c_str());
        record_barriers(cmd, pass.barriers);
        const bool time = pos < timed;
        if (time) {
            slot.names.push_back(pass.name);
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, slot.pool.get(), uint32_t(2 * pos));
        }
        if (pass.execute) {
            PassContext context(cmd, graph, p, physical_);
            pass.execute(context);
        }
        if (time)
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, slot.pool.get(), uint32_t(2 * pos + 1));
        ctx_.end_label(cmd);
        if (split) clock_timings_.push_back({pass.name, (*split)(cmd)});
    }
    record_barriers(cmd, graph.final_barriers);
}

void Executor::poll_timings() {
    // Oldest first, so `latest_` ends at the newest frame that is ready.
    std::vector<QuerySlot*> pending;
    for (QuerySlot& s : slots_)
        if (s.pending) pending.push_back(&s);
    std::sort(pending.begin(), pending.end(), [](auto* a, auto* b) { return a->frame < b->frame; });
    for (QuerySlot* s : pending) {
        const uint32_t count = uint32_t(2 * s->names.size());
        std::vector<uint64_t> data(2 * size_t(count)); // (value, availability) per query
        VkResult result = KMR_VK_CHECK(vkGetQueryPoolResults(
            ctx_.device(), s->pool.get(), 0, count, data.size() * sizeof(uint64_t), data.data(), 2 * sizeof(uint64_t),
            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT));
        bool ready = result == VK_SUCCESS;
        for (uint32_t q = 0; q < count && ready; ++q)
            ready = data[2 * q + 1] != 0;
        if (!ready) break; // later frames are not ready either
        FrameTimings t;
        t.frame = s->frame;
        t.culled = s->culled;
        for (size_t i = 0; i < s->names.size(); ++i) {
            uint64_t ticks = (data[4 * i + 2] - data[4 * i]) & timestamp_mask_;
            t.passes.push_back({s->names[i], double(ticks) * ctx_.timestamp_period_ns() * 1e-6});
        }
        latest_ = std::move(t);
        s->pending = false;
    }
}

const FrameTimings& Executor::timings() {
    poll_timings();
    return latest_;
}

} // namespace kmr::graph
