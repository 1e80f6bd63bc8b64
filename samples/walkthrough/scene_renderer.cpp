#include "scene_renderer.hpp"

#include "komorebi/vk/context.hpp"

namespace kmr::walkthrough {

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
    const LitView lit = add_lit_view(graph, *dappled_, lighting_, {settings, camera}, target, extent, frame_index);
    frame_ = lit.view.levels.empty() ? DappledFrame{} : lit.view.levels.front();
    return lit.color;
}

} // namespace kmr::walkthrough
