// pcss: the soft-shadow baseline engines ship today, PCSS (percentage-closer soft
// shadows): a Poisson-disk blocker search over the sun pass's nearest-caster depth, then
// a Poisson-disk PCF of 16, 32 or 64 taps at the physically sized radius r = t tan(alpha)
// (shaders/methods/sun_kernel_pcss.comp). It is a yardstick for the benchmark, not one of the
// module's methods: it assumes a disk, ignores partial opacity and samples instead of
// integrating, so `auto` never picks it.
#include "komorebi/base/error.hpp"
#include "komorebi/vk/transfer.hpp"
#include "method.hpp"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <string>
#include <vector>

namespace kmr {

namespace {

using graph::ImageHandle;
using vk::Slot;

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

/// `count` points in the unit disk, at least a Poisson-disk distance apart (Mitchell's
/// best candidate, fixed seed: the same points every run).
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
            for (const glm::vec2& p : points)
                gap = std::min(gap, double(glm::dot(p - q, p - q)));
            if (gap > best_gap) best_gap = gap, best = q;
        }
        points.push_back(best);
    }
    return points;
}

class Pcss final : public SunKernelMethod {
  public:
    static constexpr int kMaxTaps = PcssOptions::kMaxTaps;

    explicit Pcss(const MethodSetup& s)
        : core_(s.core), kernel_(s.ctx, "sun_kernel_pcss.comp",
                                 {{"nearest", Slot::StorageImage},
                                  {"taps", Slot::StorageBuffer},
                                  {"visibility", Slot::StorageImage},
                                  {"sun_map", Slot::StorageImage}},
                                 sizeof(gpu::PcssPush)) {
        // The Poisson disks of n = 1..kMaxTaps points back to back (16 KiB).
        std::vector<glm::vec2> all;
        first_.assign(kMaxTaps + 1, 0);
        for (int n = 1; n <= kMaxTaps; ++n) {
            first_[n] = static_cast<int>(all.size());
            const std::vector<glm::vec2> disk = poisson_disk(n, 0x9e3779b9u + uint32_t(n));
            all.insert(all.end(), disk.begin(), disk.end());
        }
        const VkDeviceSize bytes = all.size() * sizeof(glm::vec2);
        taps_ = vk::Buffer(s.ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false,
                                   "pcss.poisson_disks"});
        s.uploads.buffer(taps_, all.data(), bytes);
    }

    KernelOutputs add(KernelFrame& k) override {
        const PcssOptions& o = k.settings.pcss;
        for (int n : {o.blocker_taps, o.pcf_taps})
            if (n < 1 || n > kMaxTaps)
                throw InputError("pcss: tap count " + std::to_string(n) + " is outside [1, " +
                                 std::to_string(kMaxTaps) + "]");
        // The same radius limit as the SAT kernels (a 127-texel search), so no method is
        // allowed a larger kernel than another.
        const gpu::PcssPush push{
            pack(k.ls()),   core_.tan_alpha(), float(SunKernelPass::kMaxRadius), kDepthBias,        0.0f,
            o.blocker_taps, o.pcf_taps,        first_[o.blocker_taps],           first_[o.pcf_taps]};
        struct Data {
            ImageHandle nearest, visibility, sun_map;
        };
        return {k.graph
                    .add_pass<Data>(
                        "kernel.pcss", graph::PassKind::Compute,
                        [&](graph::PassBuilder& b, Data& d) {
                            d.nearest = b.read_storage(k.frame.nearest);
                            d.sun_map = b.read_storage(k.frame.sun_map);
                            d.visibility = b.write_storage(k.create_visibility(b));
                        },
                        [this, push, ls = k.ls()](const Data& d, graph::PassContext& c) {
                            kernel_.dispatch(c.cmd(),
                                             {vk::storage_image(c.view(d.nearest)), vk::storage_buffer(taps_.handle()),
                                              vk::storage_image(c.view(d.visibility)),
                                              vk::storage_image(c.view(d.sun_map))},
                                             push, kernel_groups(ls));
                        })
                    .visibility};
    }

  private:
    const SunKernelPass& core_;
    vk::ComputeKernel kernel_;
    vk::Buffer taps_;
    std::vector<int> first_; ///< first point of the disk of n taps, by n
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Pcss>(const MethodSetup& setup) {
    return std::make_unique<Pcss>(setup);
}

} // namespace kmr
