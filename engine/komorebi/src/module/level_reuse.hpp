#pragma once
// Reuse of a view's cascade levels. With still wind and the same sun, a level whose window
// (its receivers and texel) did not move would draw the same sun map and compute the same V
// bit for bit, so kmr::Module keeps a copy of each level's images and a later frame samples
// those instead of running the level's passes again: a still frame costs view_visibility
// alone. The windows snap to a grid of whole texels (plan/cascades.hpp), so a camera walking a
// few centimetres keeps them; a level it walks out of is computed again.
//
// With wind the leaves move every frame, by centimetres: a level is kept where it may lag the
// wind (CascadeOptions::wind_refresh: the far levels on alternate frames by default), draws
// its casters at rest (still_casters_from) or where the motion over a frame stays within
// CascadeOptions::cache_motion_texels of its texels (plan_view decides). The kept images cost 28 bytes a texel (V, sums
// and T, nearest depths) per level, and 16 more per height slab where level 0 gives off-ground receivers its slabs.

#include "frame/kept_levels.hpp"
#include "komorebi/vk/resources.hpp"

#include <array>
#include <deque>
#include <utility>
#include <vector>

namespace kmr {

/// The images of the levels a view's plan keeps (LevelPlan::keep), for the later frames that
/// reuse them (LevelPlan::reused): frame/kept_levels.hpp's store. What is kept and when it may
/// be reused is the plan's to decide (plan_view, FramePlan::kept); this holds the images.
class LevelReuse final : public KeptLevels {
  public:
    explicit LevelReuse(const vk::Context& ctx) : ctx_(ctx) {}
    /// A new frame of this camera: images replaced kFramesInFlight frames ago are freed.
    void begin_frame();
    DappledFrame import_kept(graph::RenderGraph& graph, size_t k) const override;
    void keep(graph::RenderGraph& graph, size_t k, const DappledFrame& frame) override;
    graph::ImageHandle write_far_field(graph::RenderGraph& graph, uint32_t width, uint32_t height,
                                       const DappledFrame& frame) override;
    DappledFrame import_far_field(graph::RenderGraph& graph) const override;

  private:
    struct Level {
        DappledFrame frame; ///< its description (handles of the graph that made it)
        vk::Image visibility, sun_map, nearest;
        std::vector<vk::Image> slab_maps; ///< as many as the kept frame's slab_maps
    };
    /// `image` reallocated for `ls`'s size and `format` when it has another; the old one is
    /// retired (frames in flight may still sample it).
    void fit(vk::Image& image, const LightSpace& ls, VkFormat format, const char* name);

    const vk::Context& ctx_;
    uint64_t frame_ = 0;
    std::deque<std::pair<uint64_t, vk::Image>> retired_; ///< with the frame that replaced them
    std::array<Level, kMaxLevels> levels_;
    vk::Image far_field_;
    DappledFrame far_frame_;
};

} // namespace kmr
