#pragma once
// The lighting pass: the camera's view of the scene, lit by sun irradiance x V x
// max(0, n.L) plus a sky term in linear HDR, tonemapped into an sRGB colour target.

#include "komorebi/camera.hpp"
#include "komorebi/dappled_light.hpp"
#include "komorebi/gpu_scene.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"

#include <array>
#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace kmr {

/// How the picture is shown.
enum class DisplayCurve { Srgb, ThesisGamma }; ///< sRGB, or the thesis's y = x^(1/2)

/// Inputs of one lighting frame. Views are null when the sun is down (V = 0).
struct LightingInputs {
    bool sun_active = false;          ///< the sun is up (n.L lighting applies)
    float uniform_visibility = -1.0f; ///< >= 0: V everywhere (a skipped frame); < 0: read the maps
    LightSpace ls;
    glm::dvec3 sun_direction{0, 1, 0};
    float sun_scale = 0.0f;
    WindGpu wind;
    VkImageView visibility = VK_NULL_HANDLE; ///< SHADER_READ_ONLY_OPTIMAL
    VkImageView sun_map = VK_NULL_HANDLE;    ///< SHADER_READ_ONLY_OPTIMAL
    VkImageView nearest = VK_NULL_HANDLE;    ///< SHADER_READ_ONLY_OPTIMAL
    Camera camera;
    DisplayCurve curve = DisplayCurve::Srgb;
    double sun_radius_deg = 0.2666; ///< for receivers off the ground (their kernel radius)
    /// Measurement mode: write V itself (unlit, no tonemap) into a float target.
    bool output_visibility = false;
};

class LightingPass {
  public:
    static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
    static constexpr uint32_t kFramesInFlight = 3;

    /// `color_format` is the target's format (a swapchain's, or kColorFormat offscreen).
    LightingPass(const vk::Context& ctx, const GpuScene& scene, VkFormat color_format = kColorFormat);

    /// Adds the pass to `graph`: samples the frame's V and sun map (when the sun is up),
    /// renders into `color` with a transient depth buffer, returns the written version.
    /// `inputs` supplies everything but the views, which the graph resolves.
    graph::ImageHandle add_to_graph(graph::RenderGraph& graph, const DappledFrame& frame, graph::ImageHandle color,
                                    VkExtent2D extent, const LightingInputs& inputs, uint64_t frame_index);

    /// Records the pass into `color` (COLOR_ATTACHMENT_OPTIMAL) and `depth`
    /// (DEPTH_ATTACHMENT_OPTIMAL), both cleared. `frame_index` picks the uniform slot.
    void record(VkCommandBuffer cmd, uint64_t frame_index, const LightingInputs& in, VkImageView color,
                VkImageView depth, VkExtent2D extent) const;

  private:
    const vk::Context& ctx_;
    const GpuScene& scene_;
    vk::Pipeline depth_pipeline_, pipeline_; ///< depth pre-pass (alpha test), shading (depth EQUAL)
    vk::UniqueSampler linear_, nearest_;
    vk::Image dummy_; ///< bound where the sun is down
    std::array<vk::Buffer, kFramesInFlight> uniforms_;
};

} // namespace kmr
