#pragma once
// The one loop that draws casters: the sun map, layered's slab raster and our lit view all
// bind the scene's vertex, index and instance buffers once, then per mesh push its alpha
// texture (binding 0) and its material, and draw its runs of instances (what culling left:
// visible_casters and visible_in_view in plan/frame_plan.hpp).

#include "casters/gpu_scene.hpp"
#include "komorebi/vk/pipeline.hpp"

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <span>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr {

namespace vk {
class Context;
}

/// A draw's material as the shaders' `material` vec4 reads it: alpha mode, cutoff, base alpha,
/// has texture.
glm::vec4 material_constants(const GpuMaterial& material);

/// Draws `runs` (instances of scene.draws()) with `pipeline`, which is bound here, inside a
/// rendering the caller began, viewport and scissor set; `pipeline` takes
/// caster_vertex_bindings(). Each mesh pushes its texture at binding 0 plus `extra_writes`
/// (the pass's other bindings), then `push(draw)` records its push constants, once for
/// the consecutive runs of that mesh.
void draw_casters(const vk::Context& ctx, VkCommandBuffer cmd, const GpuScene& scene, const vk::Pipeline& pipeline,
                  std::span<const DrawRun> runs, std::span<const VkWriteDescriptorSet> extra_writes,
                  const std::function<void(const GpuDraw&)>& push);

/// The pipeline of a sun raster: casters drawn along L by sun_map.vert (both faces cast),
/// `fragment_shader` with the material's texture at binding 0 and `push_bytes` of push
/// constants (sun_map.vert's block: light space, wind, material). The caller adds its targets.
vk::GraphicsPipelineDesc sun_raster_desc(const char* fragment_shader, uint32_t push_bytes);

/// Sets viewport and scissor to the whole of `extent`.
void set_full_viewport(VkCommandBuffer cmd, VkExtent2D extent);

} // namespace kmr
