// separable: the rasterized sun shape as its best rank-k separable approximation
// K ~ sum_j row_j[y] col_j[x] (SVD), convolved in two 1D passes at each receiver's own
// kernel radius r = t tan(alpha) / texel (shaders/methods/sun_kernel_separable_h.comp, _v.comp).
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
#include "komorebi/sun/separable.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/transfer.hpp"
#include "method.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace kmr {

namespace {

using graph::ImageHandle;
using vk::Slot;

constexpr int kFactorCells = 64; ///< the shape's rasterization for the SVD
constexpr VkFormat kRowsFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

sun::SeparableKernel decompose_shape(const sun::Shape& shape, const SeparableOptions& o) {
    if (o.rank < 0 || o.rank > SeparableOptions::kMaxRank)
        throw InputError("separable rank: must be in [0, " + std::to_string(SeparableOptions::kMaxRank) +
                         "] (0 = from the error budget), got " + std::to_string(o.rank));
    const sun::KernelImage k = shape.rasterize(kFactorCells, 4);
    const int rank = o.rank > 0 ? o.rank : sun::choose_rank(k, o.error_budget, SeparableOptions::kMaxRank);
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

/// One decomposition with its factors on the device and the two pipelines for its rank.
struct Decomposition {
    Decomposition(const vk::Context& ctx, vk::DeferredUploads& uploads, const sun::Shape& shape,
                  const SeparableOptions& o)
        : options(o), kernel(decompose_shape(shape, o)) {
        const std::vector<float> sums = running_sums(kernel);
        factors = vk::Buffer(ctx, {sums.size() * sizeof(float),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false,
                                   "sun.separable_factors"});
        uploads.buffer(factors, sums.data(), sums.size() * sizeof(float));
        const std::vector<vk::SpecConstant> spec = {{0, uint32_t(kernel.rank)}, {1, uint32_t(kernel.n)}};
        horizontal = vk::ComputeKernel(ctx, "sun_kernel_separable_h.comp",
                                       {{"sat", Slot::StorageImage},
                                        {"sun_map", Slot::StorageImage},
                                        {"factors", Slot::StorageBuffer},
                                        {"rows_lo", Slot::StorageImage},
                                        {"rows_hi", Slot::StorageImage},
                                        {"row_sums", Slot::StorageImage}},
                                       sizeof(gpu::SeparablePush), spec);
        vertical = vk::ComputeKernel(ctx, "sun_kernel_separable_v.comp",
                                     {{"sat", Slot::StorageImage},
                                      {"sun_map", Slot::StorageImage},
                                      {"factors", Slot::StorageBuffer},
                                      {"rows_lo", Slot::StorageImage},
                                      {"rows_hi", Slot::StorageImage},
                                      {"visibility", Slot::StorageImage}},
                                     sizeof(gpu::SeparablePush), spec);
    }
    /// Intermediate images the passes need: 1 for rank <= 4, else 2.
    int row_images() const { return kernel.rank > 4 ? 2 : 1; }

    SeparableOptions options;
    sun::SeparableKernel kernel;
    vk::Buffer factors;
    vk::ComputeKernel horizontal, vertical;
};

class Separable final : public SunKernelMethod {
  public:
    explicit Separable(const MethodSetup& s) : ctx_(s.ctx), core_(s.core), uploads_(s.uploads) {}

    void prepare(const DappledSettings& settings) override {
        const SeparableOptions& o = settings.separable;
        if (d_ && d_->options.rank == o.rank && d_->options.error_budget == o.error_budget) return;
        if (d_) uploads_.retire(d_); // frames in flight may still read its factors
        d_ = std::make_shared<Decomposition>(ctx_, uploads_, core_.shape(), o); // one SVD, ~30 ms
    }

    KernelOutputs add(KernelFrame& k) override {
        const sun::SeparableKernel& kernel = d_->kernel;
        double peak = 0.0;
        for (int row = 0; row < kernel.n; ++row)
            for (int col = 0; col < kernel.n; ++col)
                peak = std::max(peak, kernel.at(row, col));
        char text[120];
        std::snprintf(text, sizeof text, "; rank %d: kernel error %.3f, negative lobe %.0f %% of the peak", kernel.rank,
                      kernel.relative_error, peak > 0 ? 100.0 * kernel.min_value / peak : 0.0);
        KernelOutputs out;
        out.reason = text;

        const SatBuild& sat = k.sun_sat();
        const LightSpace ls = k.ls();
        const uint32_t w = ls.width, h = ls.height;
        const int images = d_->row_images();
        // The passes keep the decomposition they were recorded with alive.
        const std::shared_ptr<const Decomposition> dec = d_;
        const gpu::SeparablePush push{pack(ls), core_.tan_alpha(), core_.max_radius(), kernel.n, kernel.rank};

        struct HorizontalData {
            ImageHandle sat, row_sums, map, lo, hi;
        };
        const HorizontalData& rows = k.graph.add_pass<HorizontalData>(
            "kernel.separable_h", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, HorizontalData& d) {
                d.sat = b.read_storage(sat.sat);
                d.row_sums = b.read_storage(sat.row_sums);
                d.map = b.read_storage(k.frame.sun_map);
                d.lo = b.write_storage(b.create_image("separable_rows_lo", {w, h, kRowsFormat}));
                if (images > 1) d.hi = b.write_storage(b.create_image("separable_rows_hi", {w, h, kRowsFormat}));
            },
            [dec, push, ls, images](const HorizontalData& d, graph::PassContext& c) {
                dec->horizontal.dispatch(c.cmd(),
                                         {vk::storage_image(c.view(d.sat)), vk::storage_image(c.view(d.map)),
                                          vk::storage_buffer(dec->factors.handle()), vk::storage_image(c.view(d.lo)),
                                          vk::storage_image(c.view(images > 1 ? d.hi : d.lo)),
                                          vk::storage_image(c.view(d.row_sums))},
                                         push, kernel_groups(ls));
            });

        struct ColumnsData {
            ImageHandle sat, map, lo, hi, visibility;
        };
        out.visibility = k.graph
                             .add_pass<ColumnsData>(
                                 "kernel.separable_v", graph::PassKind::Compute,
                                 [&](graph::PassBuilder& b, ColumnsData& d) {
                                     d.sat = b.read_storage(sat.sat);
                                     d.map = b.read_storage(k.frame.sun_map);
                                     d.lo = b.read_storage(rows.lo);
                                     if (images > 1) d.hi = b.read_storage(rows.hi);
                                     d.visibility = b.write_storage(k.create_visibility(b));
                                 },
                                 [dec, push, ls, images](const ColumnsData& d, graph::PassContext& c) {
                                     dec->vertical.dispatch(
                                         c.cmd(),
                                         {vk::storage_image(c.view(d.sat)), vk::storage_image(c.view(d.map)),
                                          vk::storage_buffer(dec->factors.handle()), vk::storage_image(c.view(d.lo)),
                                          vk::storage_image(c.view(images > 1 ? d.hi : d.lo)),
                                          vk::storage_image(c.view(d.visibility))},
                                         push, kernel_groups(ls));
                                 })
                             .visibility;
        return out;
    }

  private:
    const vk::Context& ctx_;
    const SunKernelPass& core_;
    vk::DeferredUploads& uploads_;
    std::shared_ptr<Decomposition> d_; ///< built by prepare() on first use and when the options change
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Separable>(const MethodSetup& setup) {
    return std::make_unique<Separable>(setup);
}

} // namespace kmr
