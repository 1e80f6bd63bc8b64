#include "komorebi/sun_kernel_pass.hpp"

#include <algorithm>
#include <cmath>

#include "komorebi/base/error.hpp"
#include "komorebi/sun/spans.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

namespace kmr {

namespace {

constexpr int kShapeTextureSize = 256;
constexpr uint32_t kGroup2d = 8;
constexpr uint32_t kGroup1d = 64;

VkWriteDescriptorSet storage_image(uint32_t binding, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    w.pImageInfo = info;
    return w;
}

VkWriteDescriptorSet sampled_image(uint32_t binding, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w = storage_image(binding, info);
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    return w;
}

VkWriteDescriptorSet storage_buffer(uint32_t binding, const VkDescriptorBufferInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = info;
    return w;
}

VkDescriptorImageInfo general(VkImageView view, VkSampler sampler = VK_NULL_HANDLE) {
    return {sampler, view, VK_IMAGE_LAYOUT_GENERAL};
}

/// The rasterized shape and its 2x2 box-filtered mips, so a brute tap reads the shape
/// averaged over one map texel at any radius.
std::vector<std::vector<float>> shape_mips(const sun::Shape& shape) {
    sun::KernelImage k = shape.rasterize(kShapeTextureSize, 4);
    std::vector<std::vector<float>> mips;
    mips.emplace_back(k.values.begin(), k.values.end());
    for (int n = kShapeTextureSize / 2; n >= 1; n /= 2) {
        const std::vector<float>& prev = mips.back();
        std::vector<float> next(size_t(n) * n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                next[size_t(y) * n + x] = 0.25f * (prev[size_t(2 * y) * 2 * n + 2 * x] + prev[size_t(2 * y) * 2 * n + 2 * x + 1] +
                                                   prev[size_t(2 * y + 1) * 2 * n + 2 * x] +
                                                   prev[size_t(2 * y + 1) * 2 * n + 2 * x + 1]);
        mips.push_back(std::move(next));
    }
    return mips;
}

} // namespace

KernelMethod parse_kernel_method(const std::string& name) {
    if (name == "brute") return KernelMethod::Brute;
    if (name == "sat") return KernelMethod::Sat;
    if (name == "separable") return KernelMethod::Separable;
    if (name == "layered") return KernelMethod::Layered;
    if (name == "auto") return KernelMethod::Auto;
    throw InputError("--method: '" + name + "' is not a kernel method (auto, brute, sat, separable, layered)");
}

const char* kernel_method_name(KernelMethod method) {
    switch (method) {
    case KernelMethod::Brute: return "brute";
    case KernelMethod::Sat: return "sat";
    case KernelMethod::Separable: return "separable";
    case KernelMethod::Layered: return "layered";
    case KernelMethod::Auto: return "auto";
    }
    return "?";
}

SunKernelPass::SunKernelPass(const vk::Context& ctx, const sun::Shape& shape)
    : ctx_(ctx), shape_(shape), tan_alpha_(std::tan(shape.desc().radius_deg * M_PI / 180.0)) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    const auto img = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const auto tex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const auto buf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    row_sums_pipeline_ = vk::create_compute_pipeline(
        ctx, "sat_rows.comp", {vk::binding(0, img, cs), vk::binding(1, img, cs), vk::binding(2, buf, cs)},
        sizeof(LightSpaceGpu));
    hard_pipeline_ = vk::create_compute_pipeline(ctx, "sun_kernel_hard.comp",
                                                 {vk::binding(0, img, cs), vk::binding(1, img, cs)}, 0);
    columns_pipeline_ = vk::create_compute_pipeline(
        ctx, "sat_columns.comp", {vk::binding(0, img, cs), vk::binding(1, img, cs), vk::binding(2, buf, cs)}, 0);
    brute_pipeline_ = vk::create_compute_pipeline(
        ctx, "sun_kernel_brute.comp",
        {vk::binding(0, img, cs), vk::binding(1, img, cs), vk::binding(2, tex, cs), vk::binding(3, img, cs),
         vk::binding(4, img, cs)},
        sizeof(KernelPush));
    sat_pipeline_ = vk::create_compute_pipeline(ctx, "sun_kernel_sat.comp",
                                                {vk::binding(0, img, cs), vk::binding(1, buf, cs), vk::binding(2, buf, cs),
                                                 vk::binding(3, buf, cs), vk::binding(4, buf, cs), vk::binding(5, img, cs),
                                                 vk::binding(6, img, cs), vk::binding(7, buf, cs)},
                                                sizeof(KernelPush));
    tiles_pipeline_ = vk::create_compute_pipeline(ctx, "sun_kernel_tiles.comp",
                                                  {vk::binding(0, img, cs), vk::binding(1, img, cs)}, sizeof(KernelPush));
    // Never read (the push constant turns the early-out off), but a bound binding must be valid.
    no_tiles_ = vk::Image(ctx, {1, 1, kTileFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1,
                                "sun.no_tiles"});
    const uint32_t mixed = kTileMixed;
    vk::upload_image(ctx, no_tiles_, &mixed,
                     {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});

    std::vector<std::vector<float>> mips = shape_mips(shape_);
    shape_image_ = vk::Image(ctx, {kShapeTextureSize, kShapeTextureSize, VK_FORMAT_R32_SFLOAT,
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   static_cast<uint32_t>(mips.size()), "sun.shape"});
    std::vector<const void*> levels;
    for (const auto& m : mips) levels.push_back(m.data());
    vk::upload_image_levels(ctx, shape_image_, levels,
                            {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    shape_sampler_ = vk::UniqueSampler(ctx.device(), sampler);
}

void SunKernelPass::prepare(const LightSpace& ls) {
    const int wanted = std::clamp(static_cast<int>(std::ceil(ls.max_kernel_radius_texels)) + 1, 1, kMaxRadius);
    if (wanted <= table_radius_) return;
    // Frames in flight may still read the old tables; growing them is rare (the sun or
    // the receivers moved far), so wait rather than keep old buffers alive.
    if (table_radius_ >= 0) vkQueueWaitIdle(ctx_.queue());
    sun::SpanTable table = sun::build_span_table(shape_, wanted);
    auto make = [&](const void* data, size_t bytes, const char* name) {
        vk::Buffer b(ctx_, {std::max<size_t>(bytes, 16), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            false, name});
        if (bytes) vk::upload_buffer(ctx_, b, data, bytes);
        return b;
    };
    span_offsets_ = make(table.offsets.data(), table.offsets.size() * sizeof(int32_t), "sun.span_offsets");
    spans_ = make(table.spans.data(), table.spans.size() * sizeof(int32_t), "sun.spans");
    span_weights_ = make(table.weights.data(), table.weights.size() * sizeof(float), "sun.span_weights");
    table_radius_ = wanted;
}

KernelMethod SunKernelPass::resolve(KernelMethod requested, std::string* reason) const {
    if (requested != KernelMethod::Auto) {
        if (reason) *reason = "requested";
        return requested;
    }
    // Row spans are exact for binary shapes and layered for graded ones; brute pays off
    // only when every kernel is tiny.
    if (table_radius_ <= 2) {
        if (reason) *reason = "kernels of at most 2 texels: brute gathers as few taps as spans";
        return KernelMethod::Brute;
    }
    if (reason) *reason = shape_.binary() ? "binary shape: exact row spans over the SAT"
                                          : "graded shape: iso-level span layers over the SAT";
    return KernelMethod::Sat;
}

VkExtent2D SunKernelPass::tile_grid(const LightSpace& ls) {
    return {(ls.width + kTile - 1) / kTile, (ls.height + kTile - 1) / kTile};
}

SunKernelPass::KernelPush SunKernelPass::push_for(const LightSpace& ls, bool tiles) const {
    const int radius = std::max(table_radius_, 1);
    return {pack(ls), glm::vec4(float(tan_alpha_), float(radius), 0, 0), glm::ivec4(radius, tiles ? 1 : 0, 0, 0)};
}

void SunKernelPass::dispatch_2d(VkCommandBuffer cmd, const vk::Pipeline& p, const LightSpace& ls,
                                const std::vector<VkWriteDescriptorSet>& writes, bool tiles) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout.get(), 0, writes);
    KernelPush push = push_for(ls, tiles);
    vkCmdPushConstants(cmd, p.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup2d - 1) / kGroup2d, (ls.height + kGroup2d - 1) / kGroup2d, 1);
}

void SunKernelPass::record_row_sums(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map,
                                    VkImageView row_sums, VkBuffer row_t) const {
    VkDescriptorImageInfo in = general(sun_map), out = general(row_sums);
    VkDescriptorBufferInfo t{row_t, 0, VK_WHOLE_SIZE};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, row_sums_pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, row_sums_pipeline_.layout.get(), 0,
                          {storage_image(0, &in), storage_image(1, &out), storage_buffer(2, &t)});
    const LightSpaceGpu push = pack(ls);
    vkCmdPushConstants(cmd, row_sums_pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.height + kGroup1d - 1) / kGroup1d, 1, 1);
}

void SunKernelPass::record_columns(VkCommandBuffer cmd, const LightSpace& ls, VkImageView row_sums, VkImageView sat,
                                   VkBuffer sat_t) const {
    VkDescriptorImageInfo in = general(row_sums), out = general(sat);
    VkDescriptorBufferInfo t{sat_t, 0, VK_WHOLE_SIZE};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, columns_pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, columns_pipeline_.layout.get(), 0,
                          {storage_image(0, &in), storage_image(1, &out), storage_buffer(2, &t)});
    vkCmdDispatch(cmd, (ls.width + kGroup1d - 1) / kGroup1d, 1, 1);
}

void SunKernelPass::record_hard(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map,
                                VkImageView visibility) const {
    VkDescriptorImageInfo m = general(sun_map), v = general(visibility);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, hard_pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, hard_pipeline_.layout.get(), 0,
                          {storage_image(0, &m), storage_image(1, &v)});
    vkCmdDispatch(cmd, (ls.width + kGroup2d - 1) / kGroup2d, (ls.height + kGroup2d - 1) / kGroup2d, 1);
}

void SunKernelPass::record_brute(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView sun_map,
                                 VkImageView visibility) const {
    record_brute(cmd, ls, sat, sun_map, VK_NULL_HANDLE, visibility);
}

void SunKernelPass::record_brute(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView sun_map,
                                 VkImageView tiles, VkImageView visibility) const {
    VkDescriptorImageInfo s = general(sat), m = general(sun_map), v = general(visibility);
    VkDescriptorImageInfo t = general(tiles ? tiles : no_tiles_.view());
    VkDescriptorImageInfo shape{shape_sampler_.get(), shape_image_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    dispatch_2d(cmd, brute_pipeline_, ls,
                {storage_image(0, &s), storage_image(1, &m), sampled_image(2, &shape), storage_image(3, &v),
                 storage_image(4, &t)},
                tiles != VK_NULL_HANDLE);
}

void SunKernelPass::record_sat(VkCommandBuffer cmd, const LightSpace& ls, const SatInputs& in,
                               VkImageView visibility) const {
    record_sat(cmd, ls, in, VK_NULL_HANDLE, visibility);
}

void SunKernelPass::record_sat(VkCommandBuffer cmd, const LightSpace& ls, const SatInputs& in, VkImageView tiles,
                               VkImageView visibility) const {
    if (table_radius_ < 1) throw RuntimeError("SunKernelPass::record_sat before prepare()");
    VkDescriptorImageInfo s = general(in.sat), v = general(visibility);
    VkDescriptorBufferInfo r{in.row_t, 0, VK_WHOLE_SIZE}, st{in.sat_t, 0, VK_WHOLE_SIZE};
    VkDescriptorImageInfo t = general(tiles ? tiles : no_tiles_.view());
    VkDescriptorBufferInfo offsets{span_offsets_.handle(), 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo spans{spans_.handle(), 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo weights{span_weights_.handle(), 0, VK_WHOLE_SIZE};
    dispatch_2d(cmd, sat_pipeline_, ls,
                {storage_image(0, &s), storage_buffer(1, &r), storage_buffer(2, &offsets), storage_buffer(3, &spans),
                 storage_buffer(4, &weights), storage_image(5, &v), storage_image(6, &t), storage_buffer(7, &st)},
                tiles != VK_NULL_HANDLE);
}

void SunKernelPass::record_tiles(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView tiles) const {
    VkDescriptorImageInfo s = general(sat), t = general(tiles);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tiles_pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tiles_pipeline_.layout.get(), 0,
                          {storage_image(0, &s), storage_image(1, &t)});
    KernelPush push = push_for(ls);
    vkCmdPushConstants(cmd, tiles_pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    const VkExtent2D grid = tile_grid(ls);
    vkCmdDispatch(cmd, (grid.width + kGroup2d - 1) / kGroup2d, (grid.height + kGroup2d - 1) / kGroup2d, 1);
}

} // namespace kmr
