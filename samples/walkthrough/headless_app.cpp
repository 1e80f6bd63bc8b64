// --headless: the camera path flown offscreen with a fixed time step; a PNG per frame, a
// contact sheet and the profile JSON.

#include "animation.hpp"
#include "apps.hpp"
#include "camera_path.hpp"
#include "contact_sheet.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_loop.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/harness/image_io.hpp"
#include "komorebi/profile/frame_profile.hpp"
#include "komorebi/vk/context.hpp"
#include "option_values.hpp"
#include "readback.hpp"
#include "scene_renderer.hpp"
#include "stage.hpp"
#include "walk_settings.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace kmr::walkthrough {

namespace {

std::string frame_path(const std::filesystem::path& dir, uint32_t f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04u.png", f);
    return (dir / name).string();
}

} // namespace

int run_headless(const Options& o) {
    const std::filesystem::path out(o.out);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError("--out: cannot create '" + o.out + "': " + ec.message());

    WalkSettings settings = settings_from(o);
    Stage stage(settings.sun, o.scene, o.ground_plane);
    const CameraPath path = find_camera_path(o.camera_path);
    vk::Context ctx(vk::ContextOptions{"komorebi-walkthrough"});
    std::fprintf(stderr, "device: %s\n", ctx.device_info().name.c_str());
    const VkFormat format = LightingPass::kColorFormat;
    SceneRenderer renderer(ctx, stage.scene(), stage.origin(), format,
                           sun::Shape::create(shape_desc(settings.sun, assets_dir())), cascade_options(o));
    FrameLoop loop(ctx);
    ImageReadback readback(ctx);
    const VkExtent2D extent{o.width, o.height};
    vk::Image color_image(ctx, {o.width, o.height, format,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1, "view"});
    ContactSheet sheet(o.width, o.height, o.frames);
    Animation animation(o.width, o.height, o.animation_fps);

    // What the cascade levels did over the run (rendered, filtered, kept), for the profile.
    double levels = 0, computed = 0, rendered = 0, filtered = 0, kept = 0;
    for (uint32_t f = 0; f < o.frames; ++f) {
        const double seconds = f * o.time_step; // fixed step: the same frames every run
        // --camera with the fixed path holds the view still; the other paths fly as scripted.
        const Camera camera = o.camera && o.camera_path == "fixed" ? *o.camera : path(stage.canopy(), seconds);
        const DappledSettings dappled = dappled_settings(settings, seconds);
        loop.run([&](graph::RenderGraph& g) {
            graph::ImportedImage imported;
            imported.image = color_image.handle();
            imported.view = color_image.view();
            imported.desc = {o.width, o.height, format, 1, color_image.desc().usage};
            imported.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
            imported.final = {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
            graph::ImageHandle color = g.import_image("view", imported);
            color = renderer.add(g, color, extent, dappled, camera, f);
            readback.add_copy(g, color, extent, format);
        });

        for (const DappledFrame& level : renderer.last_levels()) {
            levels += 1;
            computed += level.texels.kept == 0 ? 1 : 0;
            rendered += double(level.texels.rendered);
            filtered += double(level.texels.filtered);
            kept += double(level.texels.kept);
        }
        const std::vector<uint8_t> rgba = readback.rgba();
        write_png(frame_path(out, f), o.width, o.height, rgba.data());
        sheet.offer(f, rgba);
        if (!o.animation.empty()) animation.add(rgba);
    }
    if (!o.animation.empty()) {
        animation.write(o.animation);
        std::fprintf(stderr, "wrote %s (%zu frames at %u fps, animated GIF)\n", o.animation.c_str(), animation.frames(),
                     o.animation_fps);
    }
    sheet.write((out / "contact_sheet.png").string());
    const DappledFrame& last = renderer.last_frame();
    profile::FrameProfile profile = loop.profile();
    if (last.active) profile.set_note("level0.off_ground", last.off_ground.name);
    profile.set_note("wind_refresh", samples::wind_refresh_text(o.wind_refresh));
    const double frames = std::max(1.0, double(o.frames));
    profile.set_fact("levels_per_frame", levels / frames);
    profile.set_fact("levels_computed_per_frame", computed / frames);
    profile.set_fact("texels_rendered_per_frame", rendered / frames);
    profile.set_fact("texels_filtered_per_frame", filtered / frames); // at most: marked levels filter their read tiles
    profile.set_fact("texels_kept_per_frame", kept / frames);
    profile.write_json((out / "profile.json").string(), ctx.device_info().name,
                       last.active ? kernel_method_name(last.method) : "none");
    profile.write_chrome_trace((out / "trace.json").string(), ctx.device_info().name);

    if (last.active)
        std::fprintf(stderr, "last frame: sun %.1f / %.1f deg, sun map %ux%u, texel %.1f mm, method %s (%s)\n",
                     settings.sun.elevation_deg, settings.sun.azimuth_deg, last.ls.width, last.ls.height,
                     last.ls.texel * 1e3, kernel_method_name(last.method), last.method_reason.c_str());
    if (last.active) std::fprintf(stderr, "last frame: off the ground: %s\n", last.off_ground.name.c_str());
    std::fprintf(stderr, "wrote %u frames, contact_sheet.png, profile.json and trace.json (Perfetto) to %s\n", o.frames,
                 o.out.c_str());
    for (const std::string& name : profile.pass_names())
        std::fprintf(stderr, "  %-10s GPU %.2f ms median, %.2f ms p95\n", name.c_str(), profile.pass(name).median,
                     profile.pass(name).p95);
    std::fprintf(stderr, "  total GPU %.2f ms median; frame (CPU, with the wait) %.2f ms median\n",
                 profile.total_gpu().median, profile.cpu().median);
    std::fprintf(stderr,
                 "  cascade levels per frame: %.2f computed of %.2f (wind refresh %s); texels per frame %.2f M "
                 "rendered, at most %.2f M filtered, %.2f M kept\n",
                 computed / frames, levels / frames, samples::wind_refresh_text(o.wind_refresh).c_str(),
                 rendered / frames * 1e-6, filtered / frames * 1e-6, kept / frames * 1e-6);
    std::fprintf(stderr, "frames %u, validation messages %u\n", o.frames, ctx.messages().total());
    if (o.require_clean_validation && ctx.messages().total() != 0) return 1;
    return 0;
}

} // namespace kmr::walkthrough
