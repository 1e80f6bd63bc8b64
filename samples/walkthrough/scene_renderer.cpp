#include "scene_renderer.hpp"

#include "komorebi/vk/context.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::walkthrough {

GroundRect receivers_for_view(const Camera& camera, double aspect, const GroundRect& footprint) {
    const std::optional<GroundRect> seen = view_ground_rect(camera, aspect, 25.0);
    if (!seen) return footprint;
    GroundRect r{std::floor(std::max(seen->x0, footprint.x0) * 2.0) / 2.0,
                 std::floor(std::max(seen->z0, footprint.z0) * 2.0) / 2.0,
                 std::ceil(std::min(seen->x1, footprint.x1) * 2.0) / 2.0,
                 std::ceil(std::min(seen->z1, footprint.z1) * 2.0) / 2.0};
    if (!(r.x1 > r.x0) || !(r.z1 > r.z0)) return footprint;
    return r;
}

SceneRenderer::SceneRenderer(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin,
                             VkFormat color_format, const sun::Shape& shape)
    : ctx_(ctx), scene_(ctx, scene, origin), dappled_(std::make_unique<DappledLight>(ctx, scene_, shape)),
      lighting_(ctx, scene_, color_format) {}

void SceneRenderer::set_shape(const sun::Shape& shape) {
    vkDeviceWaitIdle(ctx_.device());
    dappled_ = std::make_unique<DappledLight>(ctx_, scene_, shape);
}

graph::ImageHandle SceneRenderer::add(graph::RenderGraph& graph, graph::ImageHandle target, VkExtent2D extent,
                                      const DappledSettings& settings, const Camera& camera, uint64_t frame_index) {
    frame_ = dappled_->add_passes(graph, settings);
    LightingInputs view;
    view.camera = camera;
    view.wind = settings.wind;
    return lighting_.add_to_graph(graph, frame_, target, extent, view, frame_index);
}

} // namespace kmr::walkthrough
