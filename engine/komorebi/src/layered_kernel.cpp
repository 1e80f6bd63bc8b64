#include "komorebi/layered_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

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

/// Mirrors the push block of shaders/common/sun_kernel.glsl as sun_kernel_layered_joint.comp reads it.
struct JointPush {
    LightSpaceGpu ls;
    glm::vec4 sun;    ///< tan(alpha), largest radius (texels), 0, 0
    glm::ivec4 table; ///< span-table radius, slab count K, grid n, shape cells
};

/// Resolution of the shape table the joint quadrature weights its points with.
constexpr int kShapeCells = 128;

constexpr uint32_t kJointBindings = 3 * LayeredKernelPass::kMaxSlabs + 2; // SATs, maps, V_k, shape, V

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

int joint_samples_per_axis(const JointOptions& o) {
    if (o.samples_per_axis != 0) {
        if (o.samples_per_axis < 2 || o.samples_per_axis > 64)
            throw InputError("joint samples per axis: must be 0 (from the error budget) or in [2, 64], got " +
                             std::to_string(o.samples_per_axis));
        return o.samples_per_axis;
    }
    if (!(o.error_budget > 0.0))
        throw InputError("joint error budget: must be > 0, got " + std::to_string(o.error_budget));
    // A shifted n x n grid over a disk cut by one straight edge: ~n cells are cut, each
    // errs by up to its own area, at random: RMS ~ sqrt(n / 6) / (pi n^2 / 4) ~ 0.5 n^-1.5.
    const double n = std::ceil(std::pow(0.5 / o.error_budget, 2.0 / 3.0));
    return int(std::clamp(n, 4.0, 32.0));
}

bool casters_need_layers(const scene::Bounds& casters, const LightSpace& ls, double sun_radius_deg,
                         std::string* reason) {
    const double lo = std::max(double(casters.min.y), 0.0), hi = double(casters.max.y);
    const double spread = hi > lo ? (hi - lo) / ls.L.y * std::tan(sun_radius_deg * M_PI / 180.0) / ls.texel : 0.0;
    const bool layers = spread >= kLayeredFromSpreadTexels;
    if (reason) {
        char text[200];
        std::snprintf(text, sizeof text,
                      layers ? "casters at depths whose kernels differ by %.1f texels: height slabs, joint where they overlap"
                             : "casters at one depth (kernels within %.1f texels)",
                      spread);
        *reason = text;
    }
    return layers;
}

LayeredKernelPass::LayeredKernelPass(const vk::Context& ctx, const sun::Shape& shape)
    : ctx_(ctx), tan_alpha_(std::tan(shape.desc().radius_deg * M_PI / 180.0)) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    const auto img = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i <= kMaxSlabs; ++i) bindings.push_back(vk::binding(i, img, cs));
    combine_ = vk::create_compute_pipeline(ctx, "sun_kernel_layered_combine.comp", bindings, sizeof(glm::ivec4));

    bindings.clear();
    for (uint32_t i = 0; i < kJointBindings; ++i)
        bindings.push_back(vk::binding(i, i == kJointBindings - 2 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : img, cs));
    joint_ = vk::create_compute_pipeline(ctx, "sun_kernel_layered_joint.comp", bindings, sizeof(JointPush));

    // Cell-averaged radiance; the weights' scale does not matter (the shader normalises).
    const sun::KernelImage k = shape.rasterize(kShapeCells, 4);
    const std::vector<float> cells(k.values.begin(), k.values.end());
    const size_t bytes = cells.size() * sizeof(float);
    shape_cells_ = vk::Buffer(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    false, "sun.layered_shape"});
    vk::upload_buffer(ctx, shape_cells_, cells.data(), bytes);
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

void LayeredKernelPass::record_joint(VkCommandBuffer cmd, const LightSpace& ls, const JointInputs& in,
                                     VkImageView visibility) const {
    std::array<VkDescriptorImageInfo, kJointBindings> infos{};
    const VkDescriptorBufferInfo shape{shape_cells_.handle(), 0, VK_WHOLE_SIZE};
    std::vector<VkWriteDescriptorSet> writes;
    for (uint32_t i = 0; i < kJointBindings; ++i) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = i;
        w.descriptorCount = 1;
        if (i == kJointBindings - 2) {
            w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w.pBufferInfo = &shape;
        } else {
            // Unused slabs repeat slab 0 and are not read.
            const size_t k = i % kMaxSlabs, slab = int(k) < in.count ? k : 0;
            const VkImageView view = i == kJointBindings - 1 ? visibility
                                     : i < kMaxSlabs         ? in.sats[slab]
                                     : i < 2 * kMaxSlabs     ? in.maps[slab]
                                                             : in.visibility[slab];
            infos[i] = {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
            w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
            w.pImageInfo = &infos[i];
        }
        writes.push_back(w);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, joint_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, joint_.layout.get(), 0, writes);
    const int radius = std::max(in.table_radius, 1);
    const JointPush push{pack(ls), glm::vec4(float(tan_alpha_), float(radius), 0, 0),
                         glm::ivec4(radius, in.count, in.samples_per_axis, kShapeCells)};
    vkCmdPushConstants(cmd, joint_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup - 1) / kGroup, (ls.height + kGroup - 1) / kGroup, 1);
}

} // namespace kmr
