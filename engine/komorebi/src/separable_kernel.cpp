#include "komorebi/separable_kernel.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

namespace kmr {

namespace {

constexpr uint32_t kGroup = 8;

sun::SeparableKernel decompose_shape(const sun::Shape& shape, const SeparableOptions& o) {
    if (o.rank < 0 || o.rank > SeparableKernelPass::kMaxRank)
        throw InputError("separable rank: must be in [0, " + std::to_string(SeparableKernelPass::kMaxRank) +
                         "] (0 = from the error budget), got " + std::to_string(o.rank));
    const sun::KernelImage k = shape.rasterize(SeparableKernelPass::kFactorCells, 4);
    const int rank = o.rank > 0 ? o.rank : sun::choose_rank(k, o.error_budget, SeparableKernelPass::kMaxRank);
    return sun::decompose(k, rank);
}

/// Running sums of each factor (term-major, columns then rows), summed in double so the
/// taps' telescoping differences lose nothing to the order of summation.
std::vector<float> running_sums(const sun::SeparableKernel& k) {
    std::vector<float> out;
    out.reserve(size_t(k.rank) * 2 * (k.n + 1));
    for (int j = 0; j < k.rank; ++j)
        for (const std::vector<float>* factor : {&k.col_weights, &k.row_weights}) {
            double sum = 0.0;
            out.push_back(0.0f);
            for (int i = 0; i < k.n; ++i) {
                sum += (*factor)[size_t(j) * k.n + i];
                out.push_back(static_cast<float>(sum));
            }
        }
    return out;
}

VkWriteDescriptorSet image_write(uint32_t binding, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    w.pImageInfo = info;
    return w;
}

VkDescriptorImageInfo general(VkImageView view) { return {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL}; }

} // namespace

SeparableKernelPass::SeparableKernelPass(const vk::Context& ctx, const sun::Shape& shape,
                                         const SeparableOptions& options)
    : ctx_(ctx), options_(options), tan_alpha_(std::tan(shape.desc().radius_deg * M_PI / 180.0)),
      kernel_(decompose_shape(shape, options)) {
    const std::vector<float> sums = running_sums(kernel_);
    factors_ = vk::Buffer(ctx, {sums.size() * sizeof(float),
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false,
                                "sun.separable_factors"});
    vk::upload_buffer(ctx, factors_, sums.data(), sums.size() * sizeof(float));

    const std::vector<vk::SpecConstant> spec = {{0, uint32_t(kernel_.rank)}, {1, uint32_t(kernel_.n)}};
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    const auto img = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const auto buf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    horizontal_ = vk::create_compute_pipeline(ctx, "sun_kernel_separable_h.comp",
                                              {vk::binding(0, img, cs), vk::binding(1, img, cs), vk::binding(2, buf, cs),
                                               vk::binding(3, img, cs), vk::binding(4, img, cs), vk::binding(5, img, cs)},
                                              sizeof(Push), spec);
    vertical_ = vk::create_compute_pipeline(ctx, "sun_kernel_separable_v.comp",
                                            {vk::binding(0, img, cs), vk::binding(1, img, cs), vk::binding(2, buf, cs),
                                             vk::binding(3, img, cs), vk::binding(4, img, cs), vk::binding(5, img, cs)},
                                            sizeof(Push), spec);
}

SeparableKernelPass::Push SeparableKernelPass::push_for(const LightSpace& ls, float max_radius) const {
    return {pack(ls), glm::vec4(float(tan_alpha_), max_radius, 0, 0), glm::ivec4(kernel_.n, kernel_.rank, 0, 0)};
}

void SeparableKernelPass::record_horizontal(VkCommandBuffer cmd, const LightSpace& ls, float max_radius,
                                            VkImageView sat, VkImageView row_sums, VkImageView sun_map,
                                            VkImageView rows_lo, VkImageView rows_hi) const {
    VkDescriptorImageInfo s = general(sat), m = general(sun_map), lo = general(rows_lo), hi = general(rows_hi),
                          rs = general(row_sums);
    VkDescriptorBufferInfo f{factors_.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet fw = image_write(2, nullptr);
    fw.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    fw.pBufferInfo = &f;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, horizontal_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, horizontal_.layout.get(), 0,
                          {image_write(0, &s), image_write(1, &m), fw, image_write(3, &lo), image_write(4, &hi),
                           image_write(5, &rs)});
    const Push push = push_for(ls, max_radius);
    vkCmdPushConstants(cmd, horizontal_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup - 1) / kGroup, (ls.height + kGroup - 1) / kGroup, 1);
}

void SeparableKernelPass::record_vertical(VkCommandBuffer cmd, const LightSpace& ls, float max_radius,
                                          VkImageView sat, VkImageView sun_map, VkImageView rows_lo,
                                          VkImageView rows_hi, VkImageView visibility) const {
    VkDescriptorImageInfo s = general(sat), m = general(sun_map), lo = general(rows_lo), hi = general(rows_hi),
                          v = general(visibility);
    VkDescriptorBufferInfo f{factors_.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet fw = image_write(2, nullptr);
    fw.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    fw.pBufferInfo = &f;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, vertical_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, vertical_.layout.get(), 0,
                          {image_write(0, &s), image_write(1, &m), fw, image_write(3, &lo), image_write(4, &hi),
                           image_write(5, &v)});
    const Push push = push_for(ls, max_radius);
    vkCmdPushConstants(cmd, vertical_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup - 1) / kGroup, (ls.height + kGroup - 1) / kGroup, 1);
}

} // namespace kmr
