#pragma once
// Reuse of a view's cascade levels. With still wind and the same sun, a level whose window
// (its receivers and texel) did not move would draw the same sun map and compute the same V
// bit for bit, so kmr::Module keeps a copy of each level's images and a later frame samples
// those instead of running the level's passes again: a still frame costs view_visibility
// alone. The windows snap to a grid of whole texels (cascades.hpp), so a camera walking a
// few centimetres keeps them; a level it walks out of is computed again.
//
// Kept only for still frames: with wind every frame's leaves move, and the copy would be
// wasted. The kept images cost 28 bytes a texel (V, sums and T, nearest depths) per level,
// and 16 more per height slab where layered gives off-ground receivers its slabs.

#include "frame/dappled_light.hpp"
#include "module/frame_reuse.hpp"
#include "komorebi/vk/resources.hpp"

#include <array>
#include <optional>
#include <vector>

namespace kmr {

class LevelReuse {
  public:
    explicit LevelReuse(const vk::Context& ctx) : ctx_(ctx) {}

    /// Level `k` as it was kept, when `settings` (that level's own) may reuse it: its
    /// description, with the kept images imported into `graph` in place of its passes'.
    std::optional<DappledFrame> reuse(graph::RenderGraph& graph, size_t k, const DappledSettings& settings) const;

    /// Remembers level `k`, computed by `frame`'s passes from `settings`: adds a pass that
    /// copies its images into the kept ones when the frame is worth keeping (active, still
    /// wind, skip rules on), and forgets the level otherwise.
    void keep(graph::RenderGraph& graph, size_t k, const DappledSettings& settings, const DappledFrame& frame);

    /// Nothing is kept (casters or sun shape replaced, Module::invalidate()).
    void forget();
    /// Level `k` is not kept (computed anew this frame and not to be kept: its copy is stale).
    void forget(size_t k);

  private:
    struct Level {
        FrameReuse reuse;
        DappledFrame frame; ///< its description (handles of the graph that made it)
        vk::Image visibility, sun_map, nearest;
        std::vector<vk::Image> slab_maps; ///< as many as the kept frame's slab_maps
    };
    const vk::Context& ctx_;
    std::array<Level, CascadeOptions::kMaxLevels> levels_;
};

} // namespace kmr
