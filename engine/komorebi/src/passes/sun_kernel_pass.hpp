#pragma once
// What the sun-kernel methods share (the methods themselves are engine/komorebi/src/methods/,
// listed in settings.hpp): the uint32 summed-area table of a sun map (two dispatches),
// which gives each receiver its mean occluder depth and the sat method its O(1) box sums,
// exactly at any map size; the tile classes of the uniform-footprint skip; and the span
// tables with the span kernel that sat and layered both run.
//
// Images (width x height of the LightSpace unless said):
//   sun map    RGBA32F from SunMapPass
//   row sums   RGBA32UI row prefix sums of the quantised map, in 8-row bands stored column
//              by column (shaders/common/sat_layout.glsl: the SAT build's walks stream)
//   row T      buffer of uint32, T's row prefix sums alone (y * width + x): the row spans' taps
//   sat T      buffer of uint32, T's 2D SAT alone, transposed (x * height + y): the strips' taps
//   sat        RGBA32UI 2D summed-area table, transposed: height x width, texel (x, y) at (y, x)
//   visibility R32F, the result, in [0, 1]
//   tiles      R32UI, one class per 8 x 8 tile (kernel.tiles): uniform tiles skip the kernel

#include "komorebi/graph/graph.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/vk/compute_kernel.hpp"
#include "komorebi/vk/deferred_uploads.hpp"
#include "komorebi/vk/resources.hpp"
#include "plan/light_space.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vulkan/vulkan.h>

namespace kmr {

/// What the SAT build of one sun map writes, as graph handles.
struct SatBuild {
    graph::ImageHandle row_sums, sat;
    graph::BufferHandle row_t, sat_t; ///< T's row sums and SAT alone, packed
};

/// Buffers that hold several maps' T row sums and T SATs, one map every `stride` bytes:
/// layered's slabs share two, so its kernels index them by slab instead of branching
/// between bindings. A SAT build into them writes the range at `offset`.
struct SharedTables {
    graph::BufferHandle row_t, sat_t;
    VkDeviceSize offset = 0;
};

class SunKernelPass {
  public:
    static constexpr VkFormat kSatFormat = VK_FORMAT_R32G32B32A32_UINT;
    static constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_SFLOAT;
    /// Largest kernel radius in texels: a (2r + 1)^2 box of 16-bit values fits in uint32.
    static constexpr int kMaxRadius = kMaxKernelRadius;
    /// Tiles of the kernels' early-out: kTile x kTile texels, one class each (kernel_tiles.glsl).
    static constexpr uint32_t kTile = 8;
    static constexpr VkFormat kTileFormat = VK_FORMAT_R32_UINT;
    /// kTileUnseen: no pixel of the view reads the tile (ViewTilesPass); its V is not written.
    enum TileClass : uint32_t { kTileMixed = 0, kTileOpen = 1, kTileOpaque = 2, kTileUnseen = 3 };
    /// The tile grid of a map: ceil(width / kTile) x ceil(height / kTile).
    static VkExtent2D tile_grid(const LightSpace& ls);
    /// Bytes of the row T and sat T buffers.
    static VkDeviceSize row_t_bytes(const LightSpace& ls) { return VkDeviceSize(ls.width) * ls.height * 4; }
    /// Bytes from one map's tables to the next in SharedTables: row_t_bytes rounded up to
    /// 256, the largest storage-buffer offset alignment a device may ask for.
    static VkDeviceSize shared_stride(const LightSpace& ls) { return (row_t_bytes(ls) + 255) / 256 * 256; }

    SunKernelPass(const vk::Context& ctx, const sun::Shape& shape);

    /// Makes the span tables cover kernels up to `ls.max_kernel_radius_texels` (clamped to
    /// kMaxRadius). Uploads, so call it outside command recording, before recording.
    void prepare(const LightSpace& ls, vk::DeferredUploads& uploads);

    /// Step 1 and 2 of the SAT. Images in GENERAL layout; `row_t` and `sat_t` hold
    /// row_t_bytes(ls); `sat` is height x width (transposed, see above).
    /// `offset`: where in the buffer the map's row_t_bytes(ls) start.
    void record_row_sums(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map, VkImageView row_sums,
                         VkBuffer row_t, VkDeviceSize offset = 0) const;
    void record_columns(VkCommandBuffer cmd, const LightSpace& ls, VkImageView row_sums, VkImageView sat,
                        VkBuffer sat_t, VkDeviceSize offset = 0) const;
    /// Both steps as the passes `rows_pass` and `columns_pass` on `sun_map`; their resources
    /// are named `resource` + "_rows", "_row_t", "", "_t", each followed by `tag`. With
    /// `shared`, T's row sums and SAT go into its buffers at its offset instead of buffers of
    /// their own (the returned handles are the buffers' new versions).
    SatBuild add_sat_build(graph::RenderGraph& graph, const LightSpace& ls, graph::ImageHandle sun_map,
                           const std::string& rows_pass, const std::string& columns_pass, const std::string& resource,
                           const std::string& tag, const SharedTables* shared = nullptr) const;

    /// kernel.tiles: classifies every tile (tile_grid(ls)) as open when its footprint, grown
    /// by the largest kernel reach of its texels, holds only T = 1, opaque when only T = 0,
    /// else mixed. O(1) a tile through the SAT. Returns the tiles image.
    /// With `view_tiles` (a view level's marks, ViewTilesPass) the tiles it leaves unseen are
    /// kTileUnseen.
    graph::ImageHandle add_tiles(graph::RenderGraph& graph, const LightSpace& ls, graph::ImageHandle sat,
                                 graph::ImageHandle view_tiles = {}) const;
    /// `tiles`, or a 1x1 stand-in when it is VK_NULL_HANDLE (the binding must be valid;
    /// the push constant's tiles_on = 0 keeps it unread).
    VkImageView tiles_or_none(VkImageView tiles) const { return tiles ? tiles : no_tiles_.view(); }

    /// The span kernel (sun_kernel_sat.comp): row spans over row sums, strips over the SAT
    /// for large kernels, uniform footprints by one SAT box; V = 1 or 0 straight away on
    /// open / opaque tiles when `tiles` is given. Every image in GENERAL.
    struct SpanInputs {
        VkImageView sat = VK_NULL_HANDLE;
        VkBuffer row_t = VK_NULL_HANDLE;
        VkBuffer sat_t = VK_NULL_HANDLE;
        VkImageView tiles = VK_NULL_HANDLE; ///< optional
    };
    void record_spans(VkCommandBuffer cmd, const LightSpace& ls, const SpanInputs& in, VkImageView visibility) const;
    /// Declares the span kernel as the pass `name` over `sat` (and `tiles`, when valid) into a
    /// new R32F image `target` of the map's size: the one span pass, sat's and each of
    /// layered's slabs'. Returns the written V.
    graph::ImageHandle add_spans(graph::RenderGraph& graph, const std::string& name, const LightSpace& ls,
                                 const SatBuild& sat, graph::ImageHandle tiles, const std::string& target) const;

    /// The span tables as sun_spans.glsl binds them: offsets, spans, weights (after prepare()).
    std::array<vk::Bound, 3> span_tables() const {
        return {vk::storage_buffer(span_offsets_.handle()), vk::storage_buffer(spans_.handle()),
                vk::storage_buffer(span_weights_.handle())};
    }

    /// Kernel radius limit the tables were built for (>= 1 once prepared).
    int table_radius() const { return table_radius_; }
    /// What the receiver search and the kernels read: tables' radius, tan(alpha).
    float max_radius() const { return float(std::max(table_radius_, 1)); }
    float tan_alpha() const { return float(tan_alpha_); }
    const sun::Shape& shape() const { return shape_; }

  private:
    const vk::Context& ctx_;
    sun::Shape shape_;
    double tan_alpha_;
    vk::ComputeKernel row_sums_, columns_, tiles_, spans_kernel_;
    vk::Image no_tiles_; ///< 1x1, bound where the early-out is off (the binding must be valid)
    int table_radius_ = -1;
    vk::Buffer span_offsets_, spans_, span_weights_;
};

} // namespace kmr
