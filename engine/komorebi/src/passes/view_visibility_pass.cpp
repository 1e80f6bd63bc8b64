#include "passes/view_visibility_pass.hpp"

#include "kernel_push.h"
#include "komorebi/base/error.hpp"
#include "komorebi/results.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "passes/work_list.hpp"
#include "plan/light_space.hpp"

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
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

/// Binding list of view_visibility.comp, in binding order.
std::vector<vk::Binding> bindings() {
    std::vector<vk::Binding> b = {{"view_depth", Slot::SampledImage}, {"levels", Slot::StorageBuffer}};
    for (const char* name : {"visibility", "sun_map", "nearest"}) // komorebi_cascades.glsl's arrays
        b.push_back({name, Slot::SampledImage, kMaxLevels});
    b.push_back({"far_field", Slot::SampledImage});
    b.push_back({"mask", Slot::StorageImage});
    b.push_back({"positions", Slot::StorageImage});
    b.insert(b.end(), kMaxSlabs, {"slab_map", Slot::SampledImage}); // level 0's
    b.push_back({"off_ground", Slot::StorageBuffer});
    return b;
}

} // namespace

glm::mat4 clip_to_local(const ViewTransform& view, glm::dvec3 origin) {
    // clip = VP * T(origin) * local.
    return glm::mat4(glm::inverse(view.view_proj * glm::translate(glm::dmat4(1.0), origin)));
}

ViewVisibilityPass::ViewVisibilityPass(const vk::Context& ctx, double sun_radius_deg)
    : ground_(ctx, "view_visibility.comp", bindings(), sizeof(gpu::ViewVisibilityPush)),
      off_ground_(ctx, "view_visibility_off_ground.comp", bindings(), sizeof(gpu::ViewVisibilityPush)),
      linear_(vk::create_clamped_sampler(ctx, VK_FILTER_LINEAR)),
      nearest_(vk::create_clamped_sampler(ctx, VK_FILTER_NEAREST)),
      tan_alpha_(float(std::tan(sun_radius_deg * M_PI / 180.0))) {
    dummy_ = vk::Image(ctx, {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             1, "view_visibility.none"});
    const float one[4] = {1, 1, 1, 1};
    vk::upload_image(
        ctx, dummy_, one,
        {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    // Its own image: the ground pass may write what is bound there, and the off-ground pass
    // samples `dummy_` after it.
    no_positions_ = vk::Image(ctx, {1, 1, kPositionFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                    1, "view_visibility.no_positions"});
    vk::upload_image(
        ctx, no_positions_, one,
        {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    for (uint32_t i = 0; i < levels_.size(); ++i)
        levels_[i] = vk::Buffer(ctx, {(kMaxLevels + 1) * sizeof(CascadeLevelGpu), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                      true, "view_visibility.levels" + std::to_string(i)});
}

glm::vec4 ViewVisibilityPass::slab_constants(const DappledFrame& f) {
    if (!f.active || f.slab_maps.empty()) return glm::vec4(0.0f);
    return {f.slab_plan.lowest, f.slab_plan.per_metre, float(f.slab_maps.size()), 0.0f};
}

std::vector<CascadeLevelGpu> ViewVisibilityPass::shader_levels(std::span<const DappledFrame> levels,
                                                               std::span<const CascadeLevel> cascades, glm::dvec3 eye) {
    if (cascades.size() < levels.size())
        throw RuntimeError("view_visibility: " + std::to_string(levels.size()) + " levels but " +
                           std::to_string(cascades.size()) + " cascades");
    std::vector<CascadeLevelGpu> out;
    for (size_t k = 0; k < levels.size(); ++k) {
        const DappledFrame& f = levels[k];
        CascadeLevelGpu lv{};
        lv.reach = glm::vec4(glm::vec3(eye), float(cascades[k].distance));
        lv.reach_blend = float(CascadeOptions::kBlendTexels * cascades[k].ground_texel);
        lv.ls = pack(f.ls);
        lv.margin = float(std::ceil(f.ls.max_kernel_radius_texels) + 1.0);
        // The map's own edge band, outside its receivers (CascadeOptions::kBlendTexels; the
        // map's 2 more texels cover the margin's rounding): only positions the view does not
        // see reach it, the view's own fade out at `reach`.
        lv.blend = f.ls.edge_texels > 2 ? float(f.ls.edge_texels - 2)
                                        : float(std::max(8.0, 0.05 * std::min(f.ls.width, f.ls.height)));
        lv.uniform_visibility = f.active ? -1.0f : f.uniform_visibility;
        lv.off_ground = {float(f.off_ground.search_taps), float(f.off_ground.kernel_taps), 0.0f, 0.0f};
        out.push_back(lv);
    }
    return out;
}

CascadeLevelGpu ViewVisibilityPass::far_level(const DappledFrame& far) {
    CascadeLevelGpu lv{};
    lv.uniform_visibility = 1.0f;
    if (!far.active) return lv;
    lv.ls = pack(far.ls);
    lv.blend = kFarFieldBlendTexels;
    lv.uniform_visibility = -1.0f;
    return lv;
}

ViewVisibilityPass::Inputs ViewVisibilityPass::inputs_of(std::span<const DappledFrame> levels,
                                                         const DappledFrame& far) {
    Inputs in;
    if (far.active) in.far_field = far.visibility;
    for (const DappledFrame& f : levels)
        in.levels.push_back(f.active ? LevelMaps{f.visibility, f.sun_map, f.nearest} : LevelMaps{});
    if (!levels.empty()) in.slab_maps = levels.front().slab_maps;
    return in;
}

ViewVisibilityPass::Written ViewVisibilityPass::add(graph::RenderGraph& graph, const Inputs& maps,
                                                    std::span<const CascadeLevelGpu> shader_levels, ImageHandle depth,
                                                    const ViewTransform& view, glm::dvec3 origin, ImageHandle mask,
                                                    ImageHandle positions, uint64_t frame_index,
                                                    float surface_visibility) {
    const std::vector<LevelMaps>& levels = maps.levels;
    if (levels.size() > kMaxLevels)
        throw InputError("view_visibility: at most " + std::to_string(kMaxLevels) + " cascade levels, got " +
                         std::to_string(levels.size()));
    struct Maps {
        ImageHandle visibility, sun_map, nearest;
    };
    struct ViewData {
        ImageHandle depth, mask, positions;
        std::array<Maps, kMaxLevels> levels;
        ImageHandle far_field;
        std::array<ImageHandle, kMaxSlabs> slabs; ///< level 0's, when it has them
        graph::BufferHandle off_ground;           ///< the list of off-ground pixels
    };
    if (shader_levels.size() != levels.size() + 1)
        throw RuntimeError("view_visibility: " + std::to_string(shader_levels.size()) + " shader levels for " +
                           std::to_string(levels.size()) + " levels and the far field");
    const std::vector<CascadeLevelGpu> gpu_levels(shader_levels.begin(), shader_levels.end());
    gpu::ViewVisibilityPush push{};
    push.inverse_view_proj = clip_to_local(view, origin);
    push.origin = glm::vec4(glm::vec3(origin), surface_visibility);
    push.tan_alpha = tan_alpha_;
    push.levels = int(levels.size());
    push.reversed_z = view.reversed_z ? 1 : 0;
    push.write_positions = positions.valid() ? 1 : 0;

    // The off-ground list: its head, then a pixel a word at most.
    const graph::ImageDesc& mask_desc = graph.resources().at(mask.index).image;
    const graph::BufferHandle empty_list =
        add_work_lists(graph, "view_visibility.lists", "view_visibility.off_ground_list",
                       kWorkListHeadBytes + VkDeviceSize(mask_desc.width) * mask_desc.height * sizeof(uint32_t), 1);

    // Both passes bind the same list of resources (bindings()); each declares what it reads
    // (the ground pass the levels' V, the off-ground pass their sun maps and nearest depths
    // and level 0's slabs) and the rest is bound to the placeholder.
    auto declare_reads = [&](PassBuilder& b, ViewData& d, bool off_ground) {
        d.depth = b.sample(depth, Shader::Compute);
        for (size_t k = 0; k < levels.size(); ++k)
            if (levels[k].visibility.valid() && !off_ground) {
                d.levels[k].visibility = b.sample(levels[k].visibility, Shader::Compute);
            } else if (levels[k].visibility.valid()) {
                d.levels[k].sun_map = b.sample(levels[k].sun_map, Shader::Compute);
                d.levels[k].nearest = b.sample(levels[k].nearest, Shader::Compute);
            }
        if (maps.far_field.valid()) d.far_field = b.sample(maps.far_field, Shader::Compute);
        if (off_ground && levels.size() > 0 && gpu_levels.front().slabs.z > 0.0f)
            for (size_t i = 0; i < maps.slab_maps.size(); ++i)
                d.slabs[i] = b.sample(maps.slab_maps[i], Shader::Compute);
    };
    auto resources = [this, frame_index](const ViewData& d, PassContext& c) {
        const vk::Buffer& buffer = levels_[frame_index % levels_.size()];
        const vk::Bound none = vk::sampled_image(dummy_.view(), nearest_.get(), VK_IMAGE_LAYOUT_GENERAL);
        std::vector<vk::Bound> r = {vk::sampled_image(c.view(d.depth), nearest_.get()),
                                    vk::storage_buffer(buffer.handle())};
        auto level_image = [&](ImageHandle Maps::*which, VkSampler sampler) {
            for (uint32_t k = 0; k < kMaxLevels; ++k) {
                const ImageHandle h = d.levels[k].*which;
                r.push_back(h.valid() ? vk::sampled_image(c.view(h), sampler) : none);
            }
        };
        level_image(&Maps::visibility, linear_.get());
        level_image(&Maps::sun_map, nearest_.get());
        level_image(&Maps::nearest, nearest_.get());
        r.push_back(d.far_field.valid() ? vk::sampled_image(c.view(d.far_field), linear_.get()) : none);
        r.push_back(vk::storage_image(c.view(d.mask)));
        r.push_back(vk::storage_image(d.positions.valid() ? c.view(d.positions) : no_positions_.view()));
        for (const ImageHandle& h : d.slabs)
            r.push_back(h.valid() ? vk::sampled_image(c.view(h), nearest_.get()) : none);
        r.push_back(vk::storage_buffer(c.buffer(d.off_ground)));
        return r;
    };

    const ViewData& written = graph.add_pass<ViewData>(
        "view_visibility", PassKind::Compute,
        [&](PassBuilder& b, ViewData& d) {
            declare_reads(b, d, false);
            d.mask = b.write_storage(mask);
            if (positions.valid()) d.positions = b.write_storage(positions);
            d.off_ground = b.write_storage(empty_list);
        },
        [this, push, gpu_levels, frame_index, resources](const ViewData& d, PassContext& c) {
            const vk::Buffer& buffer = levels_[frame_index % levels_.size()];
            std::memcpy(buffer.mapped(), gpu_levels.data(), gpu_levels.size() * sizeof(CascadeLevelGpu));
            const VkExtent2D e = c.extent(d.mask);
            ground_.dispatch(c.cmd(), std::span<const vk::Bound>(resources(d, c)), push,
                             vk::groups_2d(e.width, e.height, 8));
        });
    const ViewData& off_ground = graph.add_pass<ViewData>(
        "view_visibility.off_ground", PassKind::Compute,
        [&](PassBuilder& b, ViewData& d) {
            declare_reads(b, d, true);
            d.off_ground = b.read_storage(written.off_ground);
            b.indirect(written.off_ground);
            d.mask = b.write_storage(written.mask);
        },
        [this, push, resources](const ViewData& d, PassContext& c) {
            off_ground_.dispatch_indirect(c.cmd(), std::span<const vk::Bound>(resources(d, c)), push,
                                          c.buffer(d.off_ground), 0);
        });
    return {off_ground.mask, written.positions};
}

} // namespace kmr
