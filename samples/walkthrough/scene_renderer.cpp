#include "scene_renderer.hpp"

namespace kmr::walkthrough {

SceneRenderer::SceneRenderer(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin,
                             VkFormat color_format, const sun::Shape& shape, const CascadeOptions& cascades)
    : module_(ctx, scene, shape.desc(), origin), lighting_(ctx, module_, color_format), cascades_(cascades) {}

void SceneRenderer::set_shape(const sun::Shape& shape) {
    module_.set_shape(shape.desc());
}

graph::ImageHandle SceneRenderer::add(graph::RenderGraph& graph, graph::ImageHandle target, VkExtent2D extent,
                                      const DappledSettings& settings, const Camera& camera, uint64_t frame_index) {
    const LitView lit = add_lit_view(graph, module_, lighting_, {settings, camera, DisplayCurve::Srgb, cascades_},
                                     target, extent, frame_index);
    frame_ = lit.view.levels.empty() ? DappledFrame{} : lit.view.levels.front();
    levels_ = lit.view.levels;
    return lit.color;
}

} // namespace kmr::walkthrough
