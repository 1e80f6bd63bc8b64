#pragma once
// The separable sun-kernel method: the rasterized sun shape as its best rank-k separable
// approximation K ~ sum_j row_j[y] col_j[x] (SVD), convolved in two 1D passes at each
// receiver's own kernel radius r = t tan(alpha) / texel.
//
//   kernel.separable_h  sun map T           -> k row sums H_j (RGBA32F, 4 terms an image)
//   kernel.separable_v  H_j along the column -> V (R32F)
//
// Cost per texel: (2r + 1) taps times k terms in each pass, against (2r + 1)^2 for brute;
// O(k) where the row segment (pass 1) or the whole footprint (pass 2) is uniform.
// The approximation beyond the rank: pass 2 at receiver p reads row sums made at the
// radius of the texel (x, y + dy) they belong to, not at p's; exact where the radius is
// locally constant (a plate), blurred where the occluders' depth changes. Low ranks ring:
// the reconstructed kernel has negative lobes (SeparableKernel::min_value) and V may leave
// [0, 1] near edges; nothing is clamped.

#include <vulkan/vulkan.h>

#include "komorebi/gpu_types.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/sun/separable.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"

namespace kmr {

/// How the separable method picks its rank.
struct SeparableOptions {
    int rank = 0;               ///< 1..kMaxRank, or 0: the smallest rank within error_budget
    /// Relative Frobenius error of the 64^2 rasterized kernel, for rank 0. 0.15 gives the
    /// disk rank 4: against brute the error stops falling there (separable_test.cpp).
    double error_budget = 0.15;
};

class SeparableKernelPass {
public:
    static constexpr int kMaxRank = 8;    ///< two RGBA32F intermediates
    static constexpr int kFactorCells = 64;  ///< the shape's rasterization for the SVD
    static constexpr VkFormat kRowsFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

    /// Decomposes `shape` (one SVD, ~30 ms) and uploads the factors. Throws kmr::InputError
    /// for a rank outside [0, kMaxRank] or a negative or non-finite budget.
    SeparableKernelPass(const vk::Context& ctx, const sun::Shape& shape, const SeparableOptions& options);

    /// Rank-k decomposition in use: rank, errors, negative lobe (min_value), energy (sum).
    const sun::SeparableKernel& kernel() const { return kernel_; }
    int rank() const { return kernel_.rank; }
    /// Intermediate images the passes need: 1 for rank <= 4, else 2.
    int row_images() const { return kernel_.rank > 4 ? 2 : 1; }
    const SeparableOptions& options() const { return options_; }

    /// Pass 1. `sat` and `row_sums` are SunKernelPass's (each receiver's radius; uniform
    /// row segments), `max_radius` its table radius; `rows_hi` may equal `rows_lo` when
    /// row_images() is 1. GENERAL layouts.
    void record_horizontal(VkCommandBuffer cmd, const LightSpace& ls, float max_radius, VkImageView sat,
                           VkImageView row_sums, VkImageView sun_map, VkImageView rows_lo, VkImageView rows_hi) const;
    /// Pass 2: writes V into `visibility`.
    void record_vertical(VkCommandBuffer cmd, const LightSpace& ls, float max_radius, VkImageView sat,
                         VkImageView sun_map, VkImageView rows_lo, VkImageView rows_hi,
                         VkImageView visibility) const;

private:
    /// Mirrors the push block of shaders/common/sun_kernel.glsl.
    struct Push {
        LightSpaceGpu ls;
        glm::vec4 sun;
        glm::ivec4 table;
    };
    Push push_for(const LightSpace& ls, float max_radius) const;

    const vk::Context& ctx_;
    SeparableOptions options_;
    double tan_alpha_;
    sun::SeparableKernel kernel_;
    vk::Buffer factors_;
    vk::Pipeline horizontal_, vertical_;
};

} // namespace kmr
