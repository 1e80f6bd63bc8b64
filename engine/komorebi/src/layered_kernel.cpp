#include "komorebi/layered_kernel.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"

namespace kmr {

namespace {

constexpr uint32_t kGroup = 8;

/// Mirrors the push block of shaders/sun_layers.frag (sun_map.vert reads its first 112 bytes).
struct LayersPush {
    LightSpaceGpu ls;
    WindGpu wind;
    glm::vec4 material;
    glm::vec4 slabs;
};
static_assert(sizeof(LayersPush) <= 128);


} // namespace

SlabPlan plan_slabs(const scene::Bounds& casters, int count) {
    if (count < 1 || count > LayeredKernelPass::kMaxSlabs)
        throw InputError("layers: must be in [1, " + std::to_string(LayeredKernelPass::kMaxSlabs) + "], got " +
                         std::to_string(count));
    SlabPlan plan;
    plan.count = count;
    const float lo = std::max(float(casters.min.y), 0.0f), hi = float(casters.max.y);
    plan.lowest = lo;
    plan.per_metre = hi > lo ? float(count) / (hi - lo) : 0.0f;
    return plan;
}

LayeredKernelPass::LayeredKernelPass(const vk::Context& ctx) : ctx_(ctx) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i <= kMaxSlabs; ++i) bindings.push_back(vk::binding(i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs));
    combine_ = vk::create_compute_pipeline(ctx, "sun_kernel_layered_combine.comp", bindings, sizeof(glm::ivec4));
}

void LayeredKernelPass::prepare(const SlabPlan& plan) {
    vk::Pipeline& p = raster_.at(size_t(plan.count));
    if (p.pipeline) return;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_shader = "sun_map.vert";
    desc.fragment_shader = "sun_layers.frag";
    desc.bindings = {vk::binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)};
    desc.push_constant_bytes = sizeof(LayersPush);
    desc.vertex_bindings = {{0, sizeof(GpuVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = caster_vertex_attributes();
    desc.color_targets.assign(size_t(plan.count), {kSlabFormat, vk::Blend::AddRgbMultiplyA});
    desc.cull_mode = VK_CULL_MODE_NONE; // both faces of every triangle cast
    p = vk::create_graphics_pipeline(ctx_, desc);
}

void LayeredKernelPass::record_slabs(VkCommandBuffer cmd, const GpuScene& scene, const LightSpace& ls,
                                     const WindGpu& wind, const SlabPlan& plan,
                                     const std::array<VkImageView, kMaxSlabs>& slabs) const {
    const vk::Pipeline& pipeline = raster_.at(size_t(plan.count));
    if (!pipeline.pipeline) throw RuntimeError("LayeredKernelPass::record_slabs before prepare()");
    std::vector<VkRenderingAttachmentInfo> targets(size_t(plan.count), {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO});
    for (int k = 0; k < plan.count; ++k) {
        targets[k].imageView = slabs[k];
        targets[k].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        targets[k].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        targets[k].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        targets[k].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    }
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {ls.width, ls.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = uint32_t(plan.count);
    info.pColorAttachments = targets.data();
    vkCmdBeginRendering(cmd, &info);
    if (!scene.empty()) {
        VkViewport viewport{0, 0, float(ls.width), float(ls.height), 0, 1};
        VkRect2D scissor{{0, 0}, {ls.width, ls.height}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline.get());
        VkDeviceSize offset = 0;
        VkBuffer vb = scene.vertices().handle();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
        vkCmdBindIndexBuffer(cmd, scene.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
        LayersPush push{pack(ls), wind, {}, {plan.lowest, plan.per_metre, float(plan.count), 0.0f}};
        for (const GpuDraw& draw : scene.draws()) {
            if (!draw.casts) continue;
            VkDescriptorImageInfo image{scene.sampler(), scene.texture_view(draw.texture),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            write.dstBinding = 0;
            write.descriptorCount = 1;
            write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            write.pImageInfo = &image;
            ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout.get(), 0, {write});
            push.material = {draw.material.alpha_mode, draw.material.alpha_cutoff, draw.material.base_alpha,
                             draw.material.has_texture};
            vkCmdPushConstants(cmd, pipeline.layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof push, &push);
            vkCmdDrawIndexed(cmd, draw.index_count, 1, draw.first_index, draw.vertex_offset, 0);
        }
    }
    vkCmdEndRendering(cmd);
}

void LayeredKernelPass::record_combine(VkCommandBuffer cmd, const LightSpace& ls, int count,
                                       const std::array<VkImageView, kMaxSlabs>& slab_visibility,
                                       VkImageView visibility) const {
    std::array<VkDescriptorImageInfo, kMaxSlabs + 1> infos{};
    std::vector<VkWriteDescriptorSet> writes;
    for (int i = 0; i <= kMaxSlabs; ++i) {
        const VkImageView view = i == kMaxSlabs ? visibility : slab_visibility[size_t(i < count ? i : 0)];
        infos[size_t(i)] = {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = uint32_t(i);
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        w.pImageInfo = &infos[size_t(i)];
        writes.push_back(w);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, combine_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, combine_.layout.get(), 0, writes);
    const glm::ivec4 push(count, 0, 0, 0);
    vkCmdPushConstants(cmd, combine_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup - 1) / kGroup, (ls.height + kGroup - 1) / kGroup, 1);
}

} // namespace kmr
