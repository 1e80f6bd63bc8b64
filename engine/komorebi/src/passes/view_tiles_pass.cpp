#include "passes/view_tiles_pass.hpp"

#include "kernel_push.h"
#include "komorebi/results.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "passes/sun_kernel_pass.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace kmr {

using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Shader;
using vk::Slot;

namespace {

/// Binding list of view_tiles.comp, in binding order.
std::vector<vk::Binding> bindings() {
    std::vector<vk::Binding> b = {{"view_depth", Slot::SampledImage}};
    b.insert(b.end(), ViewTilesPass::kLevels, {"view_tiles", Slot::StorageImage});
    b.push_back({"levels", Slot::StorageBuffer});
    return b;
}

} // namespace

ViewTilesPass::ViewTilesPass(const vk::Context& ctx)
    : kernel_(ctx, "view_tiles.comp", bindings(), sizeof(gpu::ViewTilesPush)),
      nearest_(vk::create_clamped_sampler(ctx, VK_FILTER_NEAREST)) {
    unmarked_ = vk::Image(ctx, {1, 1, SunKernelPass::kTileFormat,
                                VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, "view_tiles.none"});
    const uint32_t unseen = SunKernelPass::kTileUnseen;
    vk::upload_image(
        ctx, unmarked_, &unseen,
        {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
    for (uint32_t f = 0; f < levels_.size(); ++f)
        levels_[f] = vk::Buffer(ctx, {kLevels * sizeof(CascadeLevelGpu), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true,
                                      "view_tiles.levels" + std::to_string(f)});
}

bool ViewTilesPass::kernel_reads_marks(KernelMethod run) {
    return run == KernelMethod::Sat || run == KernelMethod::Brute || run == KernelMethod::Layered;
}

ViewTilesPass::Marks ViewTilesPass::add(graph::RenderGraph& graph, const View& view, std::span<const LightSpace> levels,
                                        std::span<const CascadeLevelGpu> shader_levels,
                                        const std::array<bool, kLevels>& marked) const {
    gpu::ViewTilesPush push{};
    VkExtent2D largest{0, 0};
    for (size_t k = 0; k < levels.size() && k < kLevels; ++k)
        if (marked[k]) {
            push.marked_levels |= 1 << k;
            const VkExtent2D g = SunKernelPass::tile_grid(levels[k]);
            largest = {std::max(largest.width, g.width), std::max(largest.height, g.height)};
        }
    if (!push.marked_levels) return {};
    const std::vector<CascadeLevelGpu> gpu_levels(shader_levels.begin(), shader_levels.end());
    push.inverse_view_proj = clip_to_local(view.transform, view.origin);
    push.levels = int(levels.size());
    push.reversed_z = view.transform.reversed_z ? 1 : 0;
    struct Data {
        ImageHandle depth;
        Marks marks;
    };
    return graph
        .add_pass<Data>(
            "view_tiles", PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                d.depth = b.sample(view.depth, Shader::Compute);
                for (size_t k = 0; k < levels.size(); ++k)
                    if (marked[k]) {
                        const VkExtent2D g = SunKernelPass::tile_grid(levels[k]);
                        d.marks[k] = b.write_storage(b.create_image("view_tiles." + std::to_string(k),
                                                                    {g.width, g.height, SunKernelPass::kTileFormat}));
                    }
            },
            [this, push, gpu_levels, largest, slot = view.frame_index % levels_.size()](const Data& d, PassContext& c) {
                const vk::Buffer& buffer = levels_[slot];
                std::memcpy(buffer.mapped(), gpu_levels.data(), gpu_levels.size() * sizeof(CascadeLevelGpu));
                std::vector<vk::Bound> bound = {vk::sampled_image(c.view(d.depth), nearest_.get())};
                for (const ImageHandle& m : d.marks)
                    bound.push_back(vk::storage_image(m.valid() ? c.view(m) : unmarked_.view()));
                bound.push_back(vk::storage_buffer(buffer.handle()));
                gpu::ViewTilesPush clear = push;
                clear.clear = 1;
                kernel_.dispatch(c.cmd(), std::span<const vk::Bound>(bound), clear,
                                 vk::groups_2d(largest.width, largest.height, 8));
                // The marks overwrite the cleared tiles.
                VkMemoryBarrier2 after_clear{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
                after_clear.srcStageMask = after_clear.dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
                after_clear.srcAccessMask = after_clear.dstAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
                VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
                dep.memoryBarrierCount = 1;
                dep.pMemoryBarriers = &after_clear;
                vkCmdPipelineBarrier2(c.cmd(), &dep);
                const VkExtent2D e = c.extent(d.depth);
                kernel_.dispatch(c.cmd(), std::span<const vk::Bound>(bound), push, vk::groups_2d(e.width, e.height, 8));
            })
        .marks;
}

} // namespace kmr
