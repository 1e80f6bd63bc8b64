#pragma once
// The heads-up display (Dear ImGui 1.86, Debian's libimgui-dev): sun, wind and kernel
// controls, and the frame-time profiler. This ImGui version's Vulkan backend has no
// dynamic rendering, so the HUD draws in its own graph pass ("hud") through a small
// VkRenderPass that loads the lit picture and draws over it.

#include "frame/dappled_light.hpp"
#include "frame_stats.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/vk/unique.hpp"
#include "walk_settings.hpp"

#include <string>
#include <unordered_map>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace kmr::walkthrough {

/// What the user asked for this frame beyond editing the settings.
struct HudActions {
    bool shape_changed = false; ///< rebuild the sun shape
    bool screenshot = false;
    bool reset_camera = false;
};

/// What the HUD shows but does not edit.
struct HudInfo {
    const FrameStats* stats = nullptr;
    const DappledFrame* frame = nullptr;
    const std::vector<DappledFrame>* levels = nullptr; ///< every cascade level, finest first
    std::string device;
    std::string last_screenshot;
    glm::dvec3 camera{0.0};
    double sim_seconds = 0.0;
};

using UniqueRenderPass = vk::Unique<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = vk::Unique<VkFramebuffer, vkDestroyFramebuffer>;

class Hud {
  public:
    /// Sets ImGui up for `window` and targets of `format` (the swapchain's).
    Hud(const vk::Context& ctx, GLFWwindow* window, VkFormat format);
    ~Hud();
    Hud(const Hud&) = delete;
    Hud& operator=(const Hud&) = delete;

    /// Starts an ImGui frame and lays out the panels, editing `settings`.
    HudActions build(WalkSettings& settings, const HudInfo& info);
    /// Adds the "hud" pass drawing the panels over `target`, a swapchain image of
    /// `generation` (framebuffers of older swapchains are dropped); returns its written version.
    graph::ImageHandle add_pass(graph::RenderGraph& graph, graph::ImageHandle target, uint32_t generation);

    /// True while ImGui uses the mouse or keyboard (the camera then leaves them alone).
    bool wants_mouse() const;
    bool wants_keyboard() const;

  private:
    VkFramebuffer framebuffer(VkImageView view, VkExtent2D extent);

    const vk::Context& ctx_;
    vk::UniqueDescriptorPool pool_;
    UniqueRenderPass render_pass_;
    std::unordered_map<VkImageView, UniqueFramebuffer> framebuffers_;
    uint32_t generation_ = 0; ///< the swapchain the framebuffers belong to
};

} // namespace kmr::walkthrough
