#pragma once
// One frame of the walkthrough as render-graph passes: the dappled-light module fitted to
// the ground the camera sees, then the lighting pass into the caller's colour target.
// Shared by the window and --headless, so both draw the same pictures.

#include "komorebi/camera.hpp"
#include "komorebi/dappled_light.hpp"
#include "komorebi/gpu_scene.hpp"
#include "komorebi/lighting_pass.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/shape.hpp"

#include <memory>

namespace kmr::walkthrough {

/// The receivers worth computing for `camera`: the ground it sees within 25 m, inside the
/// shadows' `footprint`, snapped outward to 0.5 m so that small camera moves keep the
/// graph's shape (and its allocations). The footprint itself when the view holds none of it.
GroundRect receivers_for_view(const Camera& camera, double aspect, const GroundRect& footprint);

class SceneRenderer {
  public:
    /// Uploads `scene` relative to `origin`; draws into `color_format` targets.
    SceneRenderer(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin, VkFormat color_format,
                  const sun::Shape& shape);

    /// Swaps the sun's shape (rebuilds its tables). Waits for the device to go idle.
    void set_shape(const sun::Shape& shape);
    const sun::Shape& shape() const { return dappled_->shape(); }

    /// Adds this frame's passes, ending in `target`; returns the target's written version.
    graph::ImageHandle add(graph::RenderGraph& graph, graph::ImageHandle target, VkExtent2D extent,
                           const DappledSettings& settings, const Camera& camera, uint64_t frame_index);
    /// What the last add() fitted (light space, method, eclipse dimming).
    const DappledFrame& last_frame() const { return frame_; }

  private:
    const vk::Context& ctx_;
    GpuScene scene_;
    std::unique_ptr<DappledLight> dappled_;
    LightingPass lighting_;
    DappledFrame frame_;
};

} // namespace kmr::walkthrough
