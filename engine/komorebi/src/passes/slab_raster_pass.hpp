#pragma once
// sun.layers: the casters drawn along L into one map per height slab (sun_map.vert +
// sun_layers.frag), each in the sun map's format (sums, T). layered filters them; on a view's
// level 0 they also give receivers off the ground one distance per slab above them
// (slab_visibility.glsl), whichever method filters the ground.

#include "casters/gpu_scene.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/results.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "plan/light_space.hpp"

#include <array>
#include <vector>

namespace kmr {

using SlabMaps = std::array<graph::ImageHandle, kMaxSlabs>;

class SlabRasterPass {
  public:
    static constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT; ///< = SunMapPass::kSumsFormat

    SlabRasterPass(const vk::Context& ctx, const GpuScene& scene) : ctx_(ctx), scene_(scene) {}

    /// Adds sun.layers: clears `plan.count` maps of ls's size (T = 1) and draws `draws` with
    /// `wind` into their slabs' maps; the first plan.count handles are valid.
    SlabMaps add(graph::RenderGraph& graph, const LightSpace& ls, const WindGpu& wind, const SlabPlan& plan,
                 const std::vector<DrawRun>& draws);

  private:
    const vk::Pipeline& pipeline(int count);
    void record(VkCommandBuffer cmd, const LightSpace& ls, const WindGpu& wind, const SlabPlan& plan,
                const std::vector<DrawRun>& draws, const SlabMaps& maps, graph::PassContext& c);

    const vk::Context& ctx_;
    const GpuScene& scene_;
    std::array<vk::Pipeline, kMaxSlabs + 1> raster_; ///< by slab count, made when first drawn
};

} // namespace kmr
