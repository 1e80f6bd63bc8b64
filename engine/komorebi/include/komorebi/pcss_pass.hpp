#pragma once
// The soft-shadow baseline engines ship today, PCSS (percentage-closer soft shadows):
// a Poisson-disk blocker search over the nearest-caster depth, then a Poisson-disk PCF of
// 16, 32 or 64 taps at the physically sized radius r = t tan(alpha). It reads the sun
// pass's `nearest` map and writes V in light space like the module's kernel methods, so
// the benchmark runs it through the same sweep. It is a yardstick, not a method of the
// module: it assumes a disk, ignores partial opacity and samples instead of integrating.
//
//   PcssPass pcss(ctx, shape.desc().radius_deg);
//   DappledFrame frame = dappled.add_passes(graph, settings);
//   frame.visibility = pcss.add_to_graph(graph, frame, {.pcf_taps = 32});  // kernel.pcss
//   dappled.add_ground_map(graph, frame, rect, ground);  // the SAT passes are culled

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "komorebi/dappled_light.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"

namespace kmr {

/// Tap counts of one PCSS variant.
struct PcssOptions {
    int blocker_taps = 16; ///< blocker-search taps, [1, PcssPass::kMaxTaps]
    int pcf_taps = 32;     ///< filtering taps, [1, PcssPass::kMaxTaps]
};

/// `count` points in the unit disk, at least a Poisson-disk distance apart (Mitchell's
/// best candidate, fixed seed: the same points every run).
std::vector<glm::vec2> poisson_disk(int count, uint32_t seed);

class PcssPass {
public:
    static constexpr int kMaxTaps = 64;
    static constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_SFLOAT;

    /// Builds the pipeline and uploads Poisson disks of every tap count up to kMaxTaps.
    PcssPass(const vk::Context& ctx, double sun_radius_deg);

    /// Records the dispatch. `nearest` (R32F, -1 where no caster) and `visibility` in GENERAL.
    /// Throws kmr::InputError for tap counts outside [1, kMaxTaps].
    void record(VkCommandBuffer cmd, const LightSpace& ls, const PcssOptions& options, VkImageView nearest,
                VkImageView visibility) const;

    /// Adds "kernel.pcss", which reads frame.nearest, and returns its V (R32F).
    graph::ImageHandle add_to_graph(graph::RenderGraph& graph, const DappledFrame& frame,
                                    const PcssOptions& options) const;

private:
    struct Push {
        LightSpaceGpu ls;
        glm::vec4 sun;
        glm::ivec4 count;
    };

    const vk::Context& ctx_;
    double tan_alpha_;
    vk::Pipeline pipeline_;
    /// The Poisson disks of n = 1..kMaxTaps points back to back (16 KiB).
    vk::Buffer taps_;
    std::vector<uint32_t> offsets_; ///< first vec2 of the disk of n taps, by n
};

} // namespace kmr
