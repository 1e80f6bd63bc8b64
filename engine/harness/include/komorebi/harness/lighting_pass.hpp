#pragma once
// The lighting pass: the camera's view of the scene, lit by sun irradiance x V x
// max(0, n.L) plus a sky term in linear HDR, tonemapped into an sRGB colour target.

#include "casters/gpu_scene.hpp"
#include "frame/dappled_light.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/harness/view_projection.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"
#include "plan/frame_plan.hpp"
#include "plan/light_space.hpp"

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <vulkan/vulkan.h>

namespace kmr {

/// How the picture is shown.
enum class DisplayCurve { Srgb, ThesisGamma }; ///< sRGB, or the thesis's y = x^(1/2)

/// Inputs of one lighting frame.
struct LightingInputs {
    SunState sun; ///< up: n.L lighting applies, dimmed by its scale
    WindGpu wind;
    Camera camera;
    DisplayCurve curve = DisplayCurve::Srgb;
    /// What the camera's frustum holds (visible_in_view; add_lit_view fills it): the depth
    /// pre-pass and the shading draw these runs and no others.
    DrawList draws;
};

/// The camera's view in two passes around the module's per-pixel visibility: `view_depth`
/// (the depth pre-pass: alpha test only, reversed Z) and `lighting` (shading, depth tested
/// EQUAL and not written, so each pixel is shaded once however many leaves overlap it),
/// which multiplies the sun's irradiance by the view_visibility mask.
class LightingPass {
  public:
    static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
    static constexpr bool kReversedZ = true;

    /// `color_format` is the target's format (a swapchain's, or kColorFormat offscreen).
    /// It draws `module`'s casters (as they are at each frame: set_casters replaces them).
    LightingPass(const vk::Context& ctx, const Module& module, VkFormat color_format = kColorFormat);

    /// World -> clip of the view this pass renders (reversed Z), for ViewTransform.
    static glm::dmat4 view_proj(const Camera& camera, VkExtent2D extent);

    /// Adds "view_depth": a new kDepthFormat image of `extent` holding the scene's depth.
    graph::ImageHandle add_depth(graph::RenderGraph& graph, VkExtent2D extent, const LightingInputs& inputs,
                                 uint64_t frame_index);

    /// Adds "lighting": shades `color` over `depth` (from add_depth) with V per pixel from
    /// `mask` (ViewVisibilityPass::kMaskFormat; invalid: V = 0, the sun is down). Returns
    /// the written colour.
    graph::ImageHandle add_to_graph(graph::RenderGraph& graph, graph::ImageHandle color, graph::ImageHandle depth,
                                    graph::ImageHandle mask, const LightingInputs& inputs, uint64_t frame_index);

  private:
    /// Draws in.draws with `pipeline`; `mask` is bound for the shading draws.
    void draw(VkCommandBuffer cmd, const vk::Pipeline& pipeline, uint64_t frame_index, const LightingInputs& in,
              VkImageView mask, VkExtent2D extent) const;

    const vk::Context& ctx_;
    const Module& module_;
    vk::Pipeline depth_pipeline_, pipeline_; ///< depth pre-pass (alpha test), shading (depth EQUAL)
    vk::UniqueSampler nearest_;
    vk::Image dummy_; ///< bound as the mask where the sun is down, and in the depth pre-pass
    std::array<vk::Buffer, kFramesInFlight> uniforms_;
};

/// One lit view, as every sample draws it: view_depth, the module's cascades and
/// view_visibility over that depth (Module::add_view_to_graph), then lighting into `color`
/// (skipped when `color` is invalid: only V is wanted).
struct LitView {
    ViewFrame view;           ///< the levels, the mask and (with write_positions) the positions
    graph::ImageHandle color; ///< the written colour, invalid without a target
    uint64_t instances_drawn = 0, triangles_drawn = 0; ///< by each of the view's passes (frustum culled)
};
struct LitViewRequest {
    DappledSettings settings;
    Camera camera;
    DisplayCurve curve = DisplayCurve::Srgb;
    CascadeOptions cascades;
    bool write_positions = false;
    /// Fit the cascades around this camera instead of `camera`, whose depth buffer the module
    /// still lights: one camera's cascades evaluated at another's pixels (a test's way to
    /// compare two frames at the same world points).
    std::optional<Camera> cascade_camera;
};
LitView add_lit_view(graph::RenderGraph& graph, Module& module, LightingPass& lighting, const LitViewRequest& request,
                     graph::ImageHandle color, VkExtent2D extent, uint64_t frame_index);

} // namespace kmr
