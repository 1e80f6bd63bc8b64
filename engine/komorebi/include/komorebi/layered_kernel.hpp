#pragma once
// The layered sun-kernel method, for canopies whose leaves lie at many depths: the
// casters are split into K height slabs, each slab gets its own sun map, SAT and sat
// kernel at its own distance t_k (the opacity-weighted mean depth of the slab's casters
// over the receiver's footprint), and V = prod_k V_k.
//
//   sun.layers               casters                -> K slab maps (the sun map's format)
//   kernel.layered_rows.k    slab map k             -> row prefix sums       } SunKernelPass,
//   kernel.layered_columns.k row sums               -> SAT                   } as the sat
//   kernel.layered_spans.k   SAT + row sums         -> V_k                   } method
//   kernel.layered_combine   V_0 .. V_{K-1}         -> V = prod V_k
//
// Cost: one raster of the casters into K targets, then K times the sat method (memory:
// K slab maps, row sums and SATs of 16 bytes a texel each, K R32F V_k).
// The product assumes the slabs' transmittances are independent over the sun's
// footprint: exact when one slab occludes a receiver's footprint, approximate where gaps
// in two slabs overlap. K = 1 is the single-layer sat method, bit for bit.
// Slabs are uniform in height over the casters' height range: for a ground receiver
// t = h / sin e, so equal heights share a kernel radius, and a horizontal layer is never
// split across slabs at an oblique sun (a split along L leaks light at the seam).

#include <array>

#include <vulkan/vulkan.h>

#include "komorebi/gpu_scene.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/vk/pipeline.hpp"

namespace kmr {

/// How the casters are sliced: slab k holds heights [lowest + k / per_metre, + 1 / per_metre).
struct SlabPlan {
    int count = 1;
    float lowest = 0.0f;    ///< metres above the ground
    float per_metre = 0.0f; ///< slabs per metre of height (0: one slab takes everything)
};

/// Uniform slabs over the casters' height range [max(bounds.min.y, 0), bounds.max.y].
/// Throws kmr::InputError for a count outside [1, LayeredKernelPass::kMaxSlabs].
SlabPlan plan_slabs(const scene::Bounds& casters, int count);

class LayeredKernelPass {
public:
    static constexpr int kMaxSlabs = 8; ///< colour attachments of one raster
    static constexpr VkFormat kSlabFormat = VK_FORMAT_R32G32B32A32_SFLOAT; ///< = SunMapPass::kSumsFormat

    explicit LayeredKernelPass(const vk::Context& ctx);

    /// Creates the raster pipeline for `plan.count` targets if it does not exist yet.
    /// Call outside command recording.
    void prepare(const SlabPlan& plan);

    /// sun.layers: clears the plan.count targets (T = 1) and draws every caster into its
    /// slab's target. Targets in COLOR_ATTACHMENT_OPTIMAL.
    void record_slabs(VkCommandBuffer cmd, const GpuScene& scene, const LightSpace& ls, const WindGpu& wind,
                      const SlabPlan& plan, const std::array<VkImageView, kMaxSlabs>& slabs) const;

    /// kernel.layered_combine: V = product of the first `count` slab visibilities (R32F,
    /// GENERAL) into `visibility` (GENERAL).
    void record_combine(VkCommandBuffer cmd, const LightSpace& ls, int count,
                        const std::array<VkImageView, kMaxSlabs>& slab_visibility, VkImageView visibility) const;

private:
    const vk::Context& ctx_;
    std::array<vk::Pipeline, kMaxSlabs + 1> raster_; ///< by slab count
    vk::Pipeline combine_;
};

} // namespace kmr
