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
//     or kernel.layered_joint  V_k, SATs, slab maps -> V (the joint integral where needed)
//
// Cost: one raster of the casters into K targets, then K times the sat method (memory:
// K slab maps, row sums and SATs of 16 bytes a texel each, K R32F V_k), then the combine.
// The product prod V_k assumes the slabs' transmittances are independent over the sun's
// footprint: exact where at most one slab is partial over a receiver's kernel, wrong
// where gaps in two slabs line up (too dark) or are offset (too bright). The joint
// combine (JointOptions, on by default) keeps the product there and integrates
// int S(d) prod_k T_k(x + t_k d) dd directly, by quadrature over the sun's shape, where two
// or more slabs are partial. K = 1 is the single-layer sat method, bit for bit.
// Slabs are uniform in height over the casters' height range: for a ground receiver
// t = h / sin e, so equal heights share a kernel radius, and a horizontal layer is never
// split across slabs at an oblique sun (a split along L leaks light at the seam).

#include <array>
#include <string>

#include <vulkan/vulkan.h>

#include "komorebi/gpu_scene.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"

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

/// Where two or more slabs are partial over a receiver's kernel, V is their joint
/// integral over the sun's shape rather than the product of the slabs' V_k.
struct JointOptions {
    bool enabled = true;         ///< false: V = prod V_k everywhere (kernel.layered_combine)
    double error_budget = 0.004; ///< RMS quadrature error wanted at a receiver on an edge
    int samples_per_axis = 0;    ///< n of the n x n grid over the sun's square; 0: from the budget
};

/// The grid's n for `options`: samples_per_axis, or the smallest n whose error on a
/// straight edge across the sun, ~0.5 n^-1.5 for a randomly shifted grid, is within the
/// budget, clamped to [4, 32]. Throws kmr::InputError for a budget <= 0 or a non-zero
/// samples_per_axis outside [2, 64].
int joint_samples_per_axis(const JointOptions& options);

/// Whether `auto` should run layered: true when the casters' heights span kernels that
/// differ by at least kLayeredFromSpreadTexels for ground receivers,
/// (h_max - h_min) / sin(e) * tan(alpha) / texel; one mean depth per receiver then blurs
/// near and far casters alike. `reason` gets the spread and the verdict.
constexpr double kLayeredFromSpreadTexels = 1.0;
bool casters_need_layers(const scene::Bounds& casters, const LightSpace& ls, double sun_radius_deg,
                         std::string* reason = nullptr);

class LayeredKernelPass {
public:
    static constexpr int kMaxSlabs = 8; ///< colour attachments of one raster
    static constexpr VkFormat kSlabFormat = VK_FORMAT_R32G32B32A32_SFLOAT; ///< = SunMapPass::kSumsFormat

    /// `shape` is the sun's shape the joint combine integrates over.
    LayeredKernelPass(const vk::Context& ctx, const sun::Shape& shape);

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

    /// What kernel.layered_joint reads besides the push constants, per slab (first `count`).
    struct JointInputs {
        int count = 0;
        int samples_per_axis = 16;
        int table_radius = 1; ///< SunKernelPass::table_radius(): radii are clamped to it, as sat's
        std::array<VkImageView, kMaxSlabs> sats{}, maps{}, visibility{};
    };
    /// kernel.layered_joint: prod V_k where at most one slab is partial, the joint integral
    /// elsewhere, into `visibility`. Every image in GENERAL.
    void record_joint(VkCommandBuffer cmd, const LightSpace& ls, const JointInputs& in, VkImageView visibility) const;

private:
    const vk::Context& ctx_;
    double tan_alpha_;
    std::array<vk::Pipeline, kMaxSlabs + 1> raster_; ///< by slab count
    vk::Pipeline combine_, joint_;
    vk::Buffer shape_cells_; ///< the shape over its 2 alpha square, kShapeCells^2 floats
};

} // namespace kmr
