#pragma once
// One frame of the walkthrough as render-graph passes: the view's depth, then kmr::Module's
// cascades around the camera and its per-pixel visibility, then the lighting pass into the
// caller's colour target (kmr::add_lit_view), as a host drives the module.
// Shared by the window and --headless, so both draw the same pictures.

#include "komorebi/harness/lighting_pass.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/shape.hpp"
#include "plan/view_footprint.hpp"

#include <memory>
#include <vector>

namespace kmr::walkthrough {

class SceneRenderer {
  public:
    /// Uploads `scene` relative to `origin`; draws into `color_format` targets.
    SceneRenderer(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin, VkFormat color_format,
                  const sun::Shape& shape, const CascadeOptions& cascades);

    /// Swaps the sun's shape (rebuilds its tables). Waits for the device to go idle.
    void set_shape(const sun::Shape& shape);
    const sun::Shape& shape() const { return module_.shape(); }

    /// Adds this frame's passes, ending in `target`; returns the target's written version.
    graph::ImageHandle add(graph::RenderGraph& graph, graph::ImageHandle target, VkExtent2D extent,
                           const DappledSettings& settings, const Camera& camera, uint64_t frame_index);
    /// What the last add() fitted at the finest cascade level (light space, method, eclipse dimming).
    const DappledFrame& last_frame() const { return frame_; }
    /// Every cascade level of the last add(), finest first (what each ran, rendered, kept).
    const std::vector<DappledFrame>& last_levels() const { return levels_; }

  private:
    Module module_;
    LightingPass lighting_;
    CascadeOptions cascades_;
    DappledFrame frame_;
    std::vector<DappledFrame> levels_;
};

} // namespace kmr::walkthrough
