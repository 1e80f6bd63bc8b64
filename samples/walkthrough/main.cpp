// komorebi-walkthrough: the sample garden in a window, dappled light every frame.
// Windowed on any display (Xvfb included); `--frames N` exits after N frames.
// Exit codes: 0 success, 2 bad arguments, 1 failures at run time.

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "komorebi/base/error.hpp"
#include "komorebi/camera.hpp"
#include "komorebi/dappled_light.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/lighting_pass.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/swapchain.hpp"
#include "scene_setup.hpp"
#include "window.hpp"

namespace {

using namespace kmr;

struct Options {
    uint32_t frames = 0; // 0: until the window closes
    uint32_t width = 1280, height = 720;
    std::string resize_at; // "F:WxH": resize the window at frame F (exercises recreation)
    double elevation = 60, azimuth = 180;
    bool require_clean_validation = false;
};

void parse_size(const std::string& text, uint32_t& w, uint32_t& h, const char* option) {
    unsigned a = 0, b = 0;
    char x = 0;
    if (std::sscanf(text.c_str(), "%u%c%u", &a, &x, &b) != 3 || x != 'x' || a == 0 || b == 0 || a > 8192 || b > 8192)
        throw InputError(std::string(option) + ": '" + text + "' is not WxH with 1 <= W, H <= 8192");
    w = a, h = b;
}

int run(int argc, char** argv) {
    Options o;
    std::string size;
    CLI::App app{"komorebi-walkthrough: dappled sunlight under trees, in a window"};
    app.add_option("--frames", o.frames, "exit after N frames (default: when the window closes)");
    app.add_option("--size", size, "window size WxH (default 1280x720)");
    app.add_option("--sun-elevation", o.elevation, "degrees above the horizon (60)");
    app.add_option("--sun-azimuth", o.azimuth, "degrees clockwise from north (180)");
    app.add_option("--resize-at", o.resize_at, "F:WxH: resize the window at frame F (for tests)");
    app.add_flag("--require-clean-validation", o.require_clean_validation,
                 "exit 1 if the validation layers reported anything");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app.help().c_str());
        return 0;
    } catch (const CLI::ParseError& e) {
        throw InputError(e.what());
    }
    if (!size.empty()) parse_size(size, o.width, o.height, "--size");
    uint32_t resize_frame = 0, resize_w = 0, resize_h = 0;
    if (!o.resize_at.empty()) {
        const size_t colon = o.resize_at.find(':');
        if (colon == std::string::npos) throw InputError("--resize-at: expected F:WxH");
        resize_frame = static_cast<uint32_t>(std::stoul(o.resize_at.substr(0, colon)));
        parse_size(o.resize_at.substr(colon + 1), resize_w, resize_h, "--resize-at");
    }
    const sun::SunFrame sun = sun::make_sun_frame(o.elevation, o.azimuth);

    samples::Window window("Komorebi", o.width, o.height);
    vk::ContextOptions ctx_options{"komorebi-walkthrough"};
    ctx_options.instance_extensions = samples::Window::required_extensions();
    ctx_options.create_surface = [&](VkInstance instance) { return window.create_surface(instance); };
    vk::Context ctx(ctx_options);
    vk::Swapchain swapchain(ctx, [&] { return window.framebuffer_size(); });

    const scene::Scene scene = samples::load_scene("");
    // Receivers that matter: the ground the camera sees, within the shadows' footprint.
    const GroundRect footprint = samples::shadow_footprint(scene, sun);
    const Camera camera = samples::default_camera(footprint, samples::raised_caster_bounds(scene));
    GroundRect rect = footprint;
    if (auto seen = view_ground_rect(camera, double(o.width) / o.height, 60.0)) {
        rect = {std::max(seen->x0, footprint.x0), std::max(seen->z0, footprint.z0), std::min(seen->x1, footprint.x1),
                std::min(seen->z1, footprint.z1)};
        if (!(rect.x1 > rect.x0) || !(rect.z1 > rect.z0)) rect = footprint; // no shadow in view
    }
    const glm::dvec3 origin(std::round(0.5 * (rect.x0 + rect.x1)), 0.0, std::round(0.5 * (rect.z0 + rect.z1)));
    GpuScene gpu_scene(ctx, scene, origin);
    const sun::Shape shape = sun::Shape::disk();
    DappledLight dappled(ctx, gpu_scene, shape);
    LightingPass lighting(ctx, gpu_scene, swapchain.format());
    graph::Executor executor(ctx, {vk::Swapchain::kFramesInFlight + 1});

    DappledSettings settings;
    settings.sun_elevation_deg = o.elevation;
    settings.sun_azimuth_deg = o.azimuth;
    settings.receivers = rect;
    settings.ground_texel = std::max(rect.width(), rect.depth()) / 1024.0;
    LightingInputs view;
    view.camera = camera;

    uint64_t frame_index = 0;
    while (!window.should_close() && (o.frames == 0 || frame_index < o.frames)) {
        window.poll();
        if (resize_w && frame_index == resize_frame) window.resize(resize_w, resize_h);
        std::optional<vk::Swapchain::Frame> frame = swapchain.acquire();
        if (!frame) continue;
        graph::RenderGraph g;
        graph::ImportedImage target;
        target.image = frame->image;
        target.view = frame->view;
        target.desc = {frame->extent.width, frame->extent.height, frame->format, 1,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
        target.initial = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
        graph::ImageHandle swap = g.import_image("swapchain", target);
        DappledFrame lit = dappled.add_passes(g, settings);
        g.present(lighting.add_to_graph(g, lit, swap, frame->extent, view, frame_index));
        executor.execute(executor.compile(g), frame->cmd);
        swapchain.present(*frame);
        ++frame_index;
    }
    vkDeviceWaitIdle(ctx.device());
    std::fprintf(stderr, "frames %llu, swapchain generations %u, validation messages %u\n",
                 static_cast<unsigned long long>(frame_index), swapchain.generation(), ctx.messages().total());
    if (o.require_clean_validation && ctx.messages().total() != 0) return 1;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-walkthrough: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-walkthrough: error: %s\n", e.what());
        return 1;
    }
}
