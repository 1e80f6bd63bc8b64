#include "komorebi/pcss_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

namespace kmr {

namespace {

constexpr uint32_t kGroup = 8;
/// Casters closer to the receiver than this along L do not shadow it (fp32 depth noise).
constexpr float kDepthBias = 5e-4f;

/// A small PCG32 so the disks are the same with every standard library.
struct Pcg32 {
    uint64_t state;
    explicit Pcg32(uint64_t seed) : state(seed * 6364136223846793005ull + 1442695040888963407ull) {}
    uint32_t next() {
        const uint64_t old = state;
        state = old * 6364136223846793005ull + 1442695040888963407ull;
        const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    double uniform() { return next() * (1.0 / 4294967296.0); }
};

} // namespace

std::vector<glm::vec2> poisson_disk(int count, uint32_t seed) {
    Pcg32 rng(seed);
    std::vector<glm::vec2> points;
    points.reserve(static_cast<size_t>(std::max(count, 0)));
    constexpr int kCandidates = 32; // per point; more spreads the points more evenly
    while (static_cast<int>(points.size()) < count) {
        glm::vec2 best{0.0f};
        double best_gap = -1.0;
        for (int c = 0; c < kCandidates; ++c) {
            // Uniform in the unit disk (area-preserving polar map).
            const double r = std::sqrt(rng.uniform()), a = 2.0 * M_PI * rng.uniform();
            const glm::vec2 q(float(r * std::cos(a)), float(r * std::sin(a)));
            double gap = std::numeric_limits<double>::max();
            for (const glm::vec2& p : points) gap = std::min(gap, double(glm::dot(p - q, p - q)));
            if (gap > best_gap) best_gap = gap, best = q;
        }
        points.push_back(best);
    }
    return points;
}

PcssPass::PcssPass(const vk::Context& ctx, double sun_radius_deg)
    : ctx_(ctx), tan_alpha_(std::tan(sun_radius_deg * M_PI / 180.0)) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    pipeline_ = vk::create_compute_pipeline(ctx, "sun_kernel_pcss.comp",
                                            {vk::binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs),
                                             vk::binding(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                             vk::binding(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs)},
                                            sizeof(Push));
    std::vector<glm::vec2> all;
    offsets_.assign(kMaxTaps + 1, 0);
    for (int n = 1; n <= kMaxTaps; ++n) {
        offsets_[n] = static_cast<uint32_t>(all.size());
        const std::vector<glm::vec2> disk = poisson_disk(n, 0x9e3779b9u + uint32_t(n));
        all.insert(all.end(), disk.begin(), disk.end());
    }
    const VkDeviceSize bytes = all.size() * sizeof(glm::vec2);
    taps_ = vk::Buffer(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false,
                             "pcss.poisson_disks"});
    vk::upload_buffer(ctx, taps_, all.data(), bytes);
}

void PcssPass::record(VkCommandBuffer cmd, const LightSpace& ls, const PcssOptions& o, VkImageView nearest,
                      VkImageView visibility) const {
    for (int n : {o.blocker_taps, o.pcf_taps})
        if (n < 1 || n > kMaxTaps)
            throw InputError("pcss: tap count " + std::to_string(n) + " is outside [1, " + std::to_string(kMaxTaps) + "]");
    VkDescriptorImageInfo in{VK_NULL_HANDLE, nearest, VK_IMAGE_LAYOUT_GENERAL};
    VkDescriptorImageInfo out{VK_NULL_HANDLE, visibility, VK_IMAGE_LAYOUT_GENERAL};
    VkDescriptorBufferInfo taps{taps_.handle(), 0, VK_WHOLE_SIZE};
    std::vector<VkWriteDescriptorSet> writes(3, VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (uint32_t i = 0; i < 3; ++i) writes[i].dstBinding = i, writes[i].descriptorCount = 1;
    writes[0].descriptorType = writes[2].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    writes[0].pImageInfo = &in;
    writes[2].pImageInfo = &out;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[1].pBufferInfo = &taps;

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
    ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, writes);
    // The same radius limit as the SAT kernels (a 127-texel search), so no method is
    // allowed a larger kernel than another.
    const float max_radius = float(SunKernelPass::kMaxRadius);
    const Push push{pack(ls), glm::vec4(float(tan_alpha_), max_radius, kDepthBias, 0.0f),
                    glm::ivec4(o.blocker_taps, o.pcf_taps, int(offsets_[o.blocker_taps]), int(offsets_[o.pcf_taps]))};
    vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (ls.width + kGroup - 1) / kGroup, (ls.height + kGroup - 1) / kGroup, 1);
}

graph::ImageHandle PcssPass::add_to_graph(graph::RenderGraph& graph, const DappledFrame& frame,
                                          const PcssOptions& options) const {
    struct Data {
        graph::ImageHandle nearest, visibility;
    };
    const LightSpace ls = frame.ls;
    return graph
        .add_pass<Data>(
            "kernel.pcss", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, Data& d) {
                d.nearest = frame.nearest;
                b.read_storage(d.nearest);
                d.visibility = b.write_storage(b.create_image("visibility", {ls.width, ls.height, kVisibilityFormat}));
            },
            [this, ls, options](const Data& d, graph::PassContext& c) {
                record(c.cmd(), ls, options, c.view(d.nearest), c.view(d.visibility));
            })
        .visibility;
}

} // namespace kmr
