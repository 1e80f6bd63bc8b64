// The interactive loop: window, swapchain, HUD, fly camera, screenshots.

#include "apps.hpp"
#include "camera_controller.hpp"
#include "camera_path.hpp"
#include "frame_stats.hpp"
#include "hud.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/image_io.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/swapchain.hpp"
#include "readback.hpp"
#include "scene_renderer.hpp"
#include "stage.hpp"
#include "walk_settings.hpp"
#include "window.hpp"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace kmr::walkthrough {

namespace {

using Clock = std::chrono::steady_clock;

/// True on the frame a key goes down.
class KeyEdge {
  public:
    bool pressed(GLFWwindow* w, int key) {
        const bool down = glfwGetKey(w, key) == GLFW_PRESS;
        const bool edge = down && !was_down_;
        was_down_ = down;
        return edge;
    }

  private:
    bool was_down_ = false;
};

graph::ImportedImage swapchain_import(const vk::Swapchain::Frame& frame) {
    graph::ImportedImage target;
    target.image = frame.image;
    target.view = frame.view;
    target.desc = {frame.extent.width, frame.extent.height, frame.format, 1,
                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    target.initial = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
    return target;
}

std::string screenshot_path(const std::string& dir, uint32_t n) {
    char name[64];
    std::snprintf(name, sizeof name, "komorebi-%04u.png", n);
    return (std::filesystem::path(dir) / name).string();
}

} // namespace

int run_window(const Options& o) {
    WalkSettings settings = settings_from(o);
    Stage stage(settings.sun, o.scene, o.ground_plane);
    const CameraPath path = find_camera_path(o.camera_path);

    samples::Window window("Komorebi walkthrough", o.width, o.height);
    vk::ContextOptions ctx_options{"komorebi-walkthrough"};
    ctx_options.instance_extensions = samples::Window::required_extensions();
    ctx_options.create_surface = [&](VkInstance instance) { return window.create_surface(instance); };
    vk::Context ctx(ctx_options);
    vk::Swapchain swapchain(ctx, [&] { return window.framebuffer_size(); });

    SceneRenderer renderer(ctx, stage.scene(), stage.origin(), swapchain.format(),
                           sun::Shape::create(shape_desc(settings.sun, assets_dir())), cascade_options(o));
    Hud hud(ctx, window.handle(), swapchain.format());
    graph::Executor executor(ctx, {vk::Swapchain::kFramesInFlight + 1});
    ImageReadback readback(ctx);
    FrameStats stats;
    FlyCamera fly(o.camera ? *o.camera : path(stage.canopy(), 0.0));
    CursorState cursor;
    KeyEdge f12, p_key;
    std::string last_screenshot;
    uint32_t screenshots = 0;

    // Scripted runs (--frames) step time by --time-step, so they are repeatable.
    const bool scripted = o.frames != 0;
    uint64_t frame_index = 0;
    double sim_seconds = 0.0;
    Clock::time_point last = Clock::now();
    while (!window.should_close() && (!scripted || frame_index < o.frames)) {
        window.poll();
        if (o.resize_width && frame_index == o.resize_frame) window.resize(o.resize_width, o.resize_height);
        const VkExtent2D size = window.framebuffer_size();
        if (size.width == 0 || size.height == 0) { // minimised: sleep until something happens
            glfwWaitEventsTimeout(0.1);
            last = Clock::now();
            continue;
        }
        std::optional<vk::Swapchain::Frame> frame = swapchain.acquire();
        if (!frame) continue; // recreated; try again
        const Clock::time_point now = Clock::now();
        const double interval = std::chrono::duration<double>(now - last).count();
        const double real_dt = std::min(interval, 0.25); // no leaps after a stall
        last = now;
        const double dt = scripted ? o.time_step : real_dt;

        HudInfo info{&stats,
                     &renderer.last_frame(),
                     &renderer.last_levels(),
                     ctx.device_info().name,
                     last_screenshot,
                     fly.camera().position,
                     sim_seconds};
        const HudActions actions = hud.build(settings, info);
        if (actions.shape_changed) {
            try {
                renderer.set_shape(sun::Shape::create(shape_desc(settings.sun, assets_dir())));
            } catch (const InputError& e) {
                std::fprintf(stderr, "sun shape: %s\n", e.what());
            }
        }
        if (actions.reset_camera) fly = FlyCamera(o.camera ? *o.camera : path(stage.canopy(), sim_seconds));
        GLFWwindow* w = window.handle();
        bool screenshot = actions.screenshot || (o.screenshot_at && frame_index == *o.screenshot_at);
        if (!hud.wants_keyboard()) {
            // Both edge detectors see every frame (no short-circuit), or a held key fires later.
            const bool f12_down = f12.pressed(w, GLFW_KEY_F12);
            const bool p_down = p_key.pressed(w, GLFW_KEY_P);
            screenshot = screenshot || f12_down || p_down;
            if (glfwGetKey(w, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
        }
        // "fixed" starts still and lets the user fly; the other paths drive the camera.
        Camera camera;
        if (o.camera_path == "fixed") {
            fly.update(read_fly_input(w, cursor, hud.wants_mouse(), hud.wants_keyboard()), real_dt);
            camera = fly.camera();
        } else {
            camera = path(stage.canopy(), sim_seconds);
        }

        const DappledSettings dappled = dappled_settings(settings, sim_seconds);

        graph::RenderGraph g;
        graph::ImageHandle color = g.import_image("swapchain", swapchain_import(*frame));
        color = renderer.add(g, color, frame->extent, dappled, camera, frame_index);
        color = hud.add_pass(g, color, swapchain.generation());
        if (screenshot) readback.add_copy(g, color, frame->extent, frame->format);
        g.present(color);
        executor.execute(executor.compile(g), frame->cmd);
        swapchain.present(*frame);
        stats.add(executor.timings(), interval * 1e3); // wall-clock frame interval

        if (screenshot) {
            vkQueueWaitIdle(ctx.queue()); // rare: wait for the copy rather than track it
            last_screenshot = screenshot_path(o.screenshot_dir, screenshots++);
            const std::vector<uint8_t> rgba = readback.rgba();
            write_png(last_screenshot, readback.extent().width, readback.extent().height, rgba.data());
            std::fprintf(stderr, "wrote %s\n", last_screenshot.c_str());
        }
        sim_seconds += dt;
        ++frame_index;
    }
    vkDeviceWaitIdle(ctx.device());
    std::fprintf(stderr, "frames %llu, swapchain generations %u, validation messages %u\n",
                 static_cast<unsigned long long>(frame_index), swapchain.generation(), ctx.messages().total());
    std::fprintf(stderr, "median over the last 60 frames: frame %.1f ms, GPU %.1f ms\n", stats.cpu_median(),
                 stats.gpu_median());
    if (o.require_clean_validation && ctx.messages().total() != 0) return 1;
    return 0;
}

} // namespace kmr::walkthrough
