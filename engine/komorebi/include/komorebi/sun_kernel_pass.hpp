#pragma once
// The sun-kernel compute work: V(x) = sum S(delta) T(x + t delta) / sum S with each
// receiver's own kernel radius r = t tan(alpha). Every method first builds a uint32
// summed-area table of the sun map (two dispatches), which gives each receiver its mean
// occluder depth, and the sat method its O(1) box sums, exactly at any map size.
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

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "komorebi/gpu_types.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"

namespace kmr {

/// How the kernel pass computes V.
enum class KernelMethod {
    Brute,     ///< gather over the rasterized shape, O(r^2): the yardstick
    Sat,       ///< row spans over row prefix sums, O(r) up to r = 16, then 33 strips: O(1)
    Separable, ///< rank-k SVD of the shape in two 1D passes, O(k r) (separable_kernel.hpp)
    Layered,   ///< K height slabs, each by sat at its own t, V = prod V_k (layered_kernel.hpp)
    Auto,
};

/// "brute", "sat", "separable", "layered", "auto"; throws kmr::InputError listing the
/// choices otherwise.
KernelMethod parse_kernel_method(const std::string& name);
const char* kernel_method_name(KernelMethod method);

class SunKernelPass {
public:
    static constexpr VkFormat kSatFormat = VK_FORMAT_R32G32B32A32_UINT;
    static constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_SFLOAT;
    /// Largest kernel radius in texels: a (2r + 1)^2 box of 16-bit values fits in uint32.
    static constexpr int kMaxRadius = 127;
    /// Tiles of the kernels' early-out: kTile x kTile texels, one class each (kernel_tiles.glsl).
    static constexpr uint32_t kTile = 8;
    static constexpr VkFormat kTileFormat = VK_FORMAT_R32_UINT;
    enum TileClass : uint32_t { kTileMixed = 0, kTileOpen = 1, kTileOpaque = 2 };
    /// The tile grid of a map: ceil(width / kTile) x ceil(height / kTile).
    static VkExtent2D tile_grid(const LightSpace& ls);

    SunKernelPass(const vk::Context& ctx, const sun::Shape& shape);

    /// Makes the span tables cover kernels up to `ls.max_kernel_radius_texels` (clamped to
    /// kMaxRadius). Uploads, so call it outside command recording, before record_*.
    void prepare(const LightSpace& ls);

    /// The method `auto` resolves to for this frame's radii, with the reason.
    KernelMethod resolve(KernelMethod requested, std::string* reason = nullptr) const;

    /// Step 1 and 2 of the SAT. Images in GENERAL layout.
    /// `row_t` holds row_t_bytes(ls).
    void record_row_sums(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map, VkImageView row_sums,
                         VkBuffer row_t) const;
    static VkDeviceSize row_t_bytes(const LightSpace& ls) { return VkDeviceSize(ls.width) * ls.height * 4; }
    /// `sat_t` holds row_t_bytes(ls); `sat` is height x width (transposed, see above).
    void record_columns(VkCommandBuffer cmd, const LightSpace& ls, VkImageView row_sums, VkImageView sat,
                        VkBuffer sat_t) const;
    /// What the sat kernel reads: the SAT image (receiver search, uniform footprints) and
    /// T's row prefix sums and 2D SAT as packed buffers (the spans).
    struct SatInputs {
        VkImageView sat = VK_NULL_HANDLE;
        VkBuffer row_t = VK_NULL_HANDLE;
        VkBuffer sat_t = VK_NULL_HANDLE;
    };
    /// The gather. `sun_map` and `sat` in GENERAL, `visibility` in GENERAL.
    void record_brute(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView sun_map,
                      VkImageView visibility) const;
    /// Hard visibility V = T, for frames whose kernels are all under half a texel.
    void record_hard(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map, VkImageView visibility) const;
    /// Row spans over row sums (strips over the SAT for large kernels); uniform footprints
    /// answered by one SAT box.
    void record_sat(VkCommandBuffer cmd, const LightSpace& ls, const SatInputs& in, VkImageView visibility) const;

    /// Classifies every tile (tile_grid(ls) texels of `tiles`, GENERAL): open when its
    /// footprint, grown by the largest kernel reach of its texels, holds only T = 1,
    /// opaque when only T = 0, else mixed. O(1) a tile through the SAT.
    void record_tiles(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView tiles) const;
    /// record_sat / record_brute that write V = 1 or 0 straight away on open / opaque
    /// tiles (the same values the kernel computes there, bit for bit; brute within 1e-5
    /// where T is within 0.5 / 65535 of 0 or 1 but not exactly).
    void record_sat(VkCommandBuffer cmd, const LightSpace& ls, const SatInputs& in, VkImageView tiles,
                    VkImageView visibility) const;
    void record_brute(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sat, VkImageView sun_map,
                      VkImageView tiles, VkImageView visibility) const;

    /// Kernel radius limit the tables were built for.
    int table_radius() const { return table_radius_; }
    const sun::Shape& shape() const { return shape_; }

private:
    struct KernelPush {
        LightSpaceGpu ls;
        glm::vec4 sun;
        glm::ivec4 table;
    };
    KernelPush push_for(const LightSpace& ls, bool tiles = false) const;
    void dispatch_2d(VkCommandBuffer cmd, const vk::Pipeline& p, const LightSpace& ls,
                     const std::vector<VkWriteDescriptorSet>& writes, bool tiles = false) const;

    const vk::Context& ctx_;
    sun::Shape shape_;
    double tan_alpha_;
    vk::Pipeline row_sums_pipeline_, columns_pipeline_, brute_pipeline_, sat_pipeline_, hard_pipeline_, tiles_pipeline_;
    vk::Image no_tiles_; ///< 1x1, bound where the early-out is off (the binding must be valid)
    vk::Image shape_image_;
    vk::UniqueSampler shape_sampler_;
    int table_radius_ = -1;
    vk::Buffer span_offsets_, spans_, span_weights_;
};

} // namespace kmr
