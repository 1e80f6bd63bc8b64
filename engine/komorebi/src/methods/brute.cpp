// brute: gathers the rasterized sun shape at each receiver's own radius, O(r^2) taps a
// texel, any shape: the yardstick of the fast methods (shaders/methods/sun_kernel_brute.comp).
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "method.hpp"

#include <cmath>

namespace kmr {

namespace {

using graph::ImageHandle;
using vk::Slot;

constexpr int kShapeTextureSize = 256;

/// The rasterized shape and its 2x2 box-filtered mips, so a tap reads the shape averaged
/// over one map texel at any radius.
std::vector<std::vector<float>> shape_mips(const sun::Shape& shape) {
    sun::KernelImage k = shape.rasterize(kShapeTextureSize, 4);
    std::vector<std::vector<float>> mips;
    mips.emplace_back(k.values.begin(), k.values.end());
    for (int n = kShapeTextureSize / 2; n >= 1; n /= 2) {
        const std::vector<float>& prev = mips.back();
        std::vector<float> next(size_t(n) * n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                next[size_t(y) * n + x] =
                    0.25f * (prev[size_t(2 * y) * 2 * n + 2 * x] + prev[size_t(2 * y) * 2 * n + 2 * x + 1] +
                             prev[size_t(2 * y + 1) * 2 * n + 2 * x] + prev[size_t(2 * y + 1) * 2 * n + 2 * x + 1]);
        mips.push_back(std::move(next));
    }
    return mips;
}

class Brute final : public SunKernelMethod {
  public:
    explicit Brute(const MethodSetup& s)
        : core_(s.core), kernel_(s.ctx, "sun_kernel_brute.comp",
                                 {{"sat", Slot::StorageImage},
                                  {"sun_map", Slot::StorageImage},
                                  {"shape", Slot::SampledImage},
                                  {"visibility", Slot::StorageImage},
                                  {"tiles", Slot::StorageImage}},
                                 sizeof(gpu::ReceiverKernelPush)) {
        std::vector<std::vector<float>> mips = shape_mips(core_.shape());
        shape_ = vk::Image(s.ctx, {kShapeTextureSize, kShapeTextureSize, VK_FORMAT_R32_SFLOAT,
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   static_cast<uint32_t>(mips.size()), "sun.shape"});
        std::vector<const void*> levels;
        for (const auto& m : mips)
            levels.push_back(m.data());
        s.uploads.image_levels(shape_, levels,
                               {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        info.magFilter = info.minFilter = VK_FILTER_LINEAR;
        info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
        info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
        info.maxLod = VK_LOD_CLAMP_NONE;
        VkSampler sampler = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateSampler(s.ctx.device(), &info, nullptr, &sampler));
        sampler_ = vk::UniqueSampler(s.ctx.device(), sampler);
    }

    KernelOutputs add(KernelFrame& k) override {
        const SatBuild& sat = k.sun_sat();
        KernelOutputs out;
        if (k.settings.skip_unneeded) out.tiles = core_.add_tiles(k.graph, k.ls(), sat.sat, k.frame.view_tiles);
        struct Data {
            ImageHandle sat, map, tiles, visibility;
        };
        out.visibility =
            k.graph
                .add_pass<Data>(
                    "kernel.brute", graph::PassKind::Compute,
                    [&](graph::PassBuilder& b, Data& d) {
                        d.sat = b.read_storage(sat.sat);
                        d.map = b.read_storage(k.frame.sun_map);
                        if (out.tiles.valid()) d.tiles = b.read_storage(out.tiles);
                        d.visibility = b.write_storage(k.create_visibility(b));
                    },
                    [this, ls = k.ls()](const Data& d, graph::PassContext& c) {
                        const VkImageView tiles = d.tiles.valid() ? c.view(d.tiles) : VK_NULL_HANDLE;
                        const gpu::ReceiverKernelPush push{pack(ls), core_.tan_alpha(), core_.max_radius(),
                                                           int(core_.max_radius()), tiles ? 1 : 0};
                        kernel_.dispatch(c.cmd(),
                                         {vk::storage_image(c.view(d.sat)), vk::storage_image(c.view(d.map)),
                                          vk::sampled_image(shape_.view(), sampler_.get()),
                                          vk::storage_image(c.view(d.visibility)),
                                          vk::storage_image(core_.tiles_or_none(tiles))},
                                         push, kernel_groups(ls));
                    })
                .visibility;
        return out;
    }

  private:
    const SunKernelPass& core_;
    vk::ComputeKernel kernel_;
    vk::Image shape_;
    vk::UniqueSampler sampler_;
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Brute>(const MethodSetup& setup) {
    return std::make_unique<Brute>(setup);
}

} // namespace kmr
