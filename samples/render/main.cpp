// komorebi-render: renders a scene's dappled sunlight headless and writes the ground
// visibility map (OpenEXR), a picture (PNG), the frame-time profile (JSON) and the
// compiled render graph (DOT). Exit codes: 0 success, 2 bad arguments or inputs, 1 a
// failure at run time.

#include "komorebi/base/error.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/harness/level_report.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/gltf.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"
#include "render_options.hpp"
#include "scene_setup.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <new>
#include <sys/resource.h>

namespace {

using namespace kmr;

void write_text(const std::string& path, const std::string& text, const char* option) {
    std::ofstream out(path);
    if (!out || !(out << text)) throw InputError(std::string(option) + ": cannot write '" + path + "'");
}

/// The registered methods as the README's table (tests/cli checks the README against it).
int list_methods() {
    std::printf("| method | what it does |\n|---|---|\n");
    for (const KernelMethodInfo& m : kernel_methods())
        std::printf("| `%s` | %s |\n", m.name, m.summary);
    return 0;
}

int list_devices() {
    const auto devices = vk::Context::list_devices();
    std::printf("%s", vk::describe_devices(devices).c_str());
    return 0;
}

/// The reference method: Embree ray tracing on the CPU, with a progress bar.
FloatImage reference_ground_map(const scene::Scene& scene, const sun::Shape& shape, const sun::SunFrame& frame,
                                const GroundRect& rect, const render::RenderOptions& o) {
    reference::Options options;
    options.samples = static_cast<int>(o.reference_samples);
    int last = -1;
    options.progress = [&last](double done) {
        const int percent = static_cast<int>(done * 100.0);
        if (percent == last) return;
        last = percent;
        std::fprintf(stderr, "\rreference: [%-50s] %3d%%", std::string(size_t(percent / 2), '#').c_str(), percent);
        if (percent == 100) std::fprintf(stderr, "\n");
    };
    FloatImage image;
    image.width = o.width;
    image.height = o.height;
    image.values = reference::ground_visibility(scene, shape, frame, rect.x0, rect.z0, rect.x1, rect.z1,
                                                static_cast<int>(o.width), static_cast<int>(o.height), options);
    return image;
}

int run(int argc, char** argv) {
    const auto started = std::chrono::steady_clock::now();
    const render::RenderOptions o = render::parse_render_options(argc, argv);
    if (o.help) {
        std::printf("%s", o.help_text.c_str());
        return 0;
    }
    if (o.list_methods) return list_methods();
    if (o.list_devices) return list_devices();

    // Validate every input before touching the GPU.
    const sun::Shape shape = sun::Shape::create(o.shape);
    if (!shape.warning().empty()) std::fprintf(stderr, "warning: %s\n", shape.warning().c_str());
    const sun::SunFrame sun = sun::make_sun_frame(o.sun_elevation, o.sun_azimuth);
    if (!sun.above_horizon())
        std::fprintf(stderr,
                     "note: the sun is at or below the horizon; the dappled-light passes are skipped (V = 0)\n");
    scene::Scene scene = samples::load_scene(o.scene);
    if (samples::apply_ground_plane(scene, o.ground_plane))
        std::fprintf(stderr,
                     "note: the scene has no ground of its own: the ground plane y = 0 is drawn as a receiver\n");
    if (!o.save_scene.empty()) {
        scene::save_gltf(scene, o.save_scene);
        std::fprintf(stderr, "wrote %s\n", o.save_scene.c_str());
    }
    const GroundRect rect = o.ground_rect ? *o.ground_rect : samples::shadow_footprint(scene, sun);

    vk::ContextOptions ctx_options{"komorebi-render"};
    ctx_options.device = o.device;
    vk::Context ctx(ctx_options);
    std::fprintf(stderr, "device: %s\n", ctx.device_info().name.c_str());

    // The local origin: the receivers' centre, snapped to whole metres.
    const glm::dvec3 origin(std::round(0.5 * (rect.x0 + rect.x1)), 0.0, std::round(0.5 * (rect.z0 + rect.z1)));
    HeadlessRenderer renderer(ctx, scene, shape, origin);
    // Start-up: options, scene load and the module's set-up (uploads, pipelines), before the first frame.
    const double startup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    const bool reference = o.method == "reference";
    HeadlessRequest request;
    request.settings.sun_elevation_deg = o.sun_elevation;
    request.settings.sun_azimuth_deg = o.sun_azimuth;
    request.settings.method = reference ? KernelMethod::Auto : parse_kernel_method(o.method);
    request.settings.receivers = rect;
    // The ground map's own sampling; the view keeps the default finest texel (1 cm).
    request.ground_map_texel = std::min(rect.width() / o.width, rect.depth() / o.height);
    request.settings.sun_map_size = o.sun_map_size;
    request.settings.separable.rank = o.separable_rank;
    request.settings.layers = o.layers;
    request.frames = o.frames;
    request.clock_passes = o.clock_passes;
    request.cascades.levels = o.cascades;
    request.cascades.far_field_distance = o.far_field;
    request.reuse_unchanged = o.level_cache;
    if (!o.visibility_out.empty() && !reference) request.ground_width = o.width, request.ground_height = o.height;
    if (!o.image_out.empty() || !o.view_visibility_out.empty())
        request.view_width = o.view_width, request.view_height = o.view_height;
    request.view_visibility = !o.view_visibility_out.empty();
    request.view_picture = !o.image_out.empty();
    // The built-in scenes are seen at eye level in a crown's shade; files from above.
    const bool builtin = o.scene.empty() || o.scene.rfind(samples::kBuiltinPrefix, 0) == 0;
    request.camera = o.camera  ? *o.camera
                     : builtin ? samples::close_up_camera(samples::canopy_view(scene, sun))
                               : samples::default_camera(rect, samples::raised_caster_bounds(scene));
    if (request.view_width)
        std::fprintf(stderr, "camera %.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f\n", request.camera.position.x,
                     request.camera.position.y, request.camera.position.z, request.camera.target.x,
                     request.camera.target.y, request.camera.target.z, request.camera.vertical_fov_deg);
    request.curve = o.display == "gamma" ? DisplayCurve::ThesisGamma : DisplayCurve::Srgb;

    HeadlessResult result = renderer.run(request);
    const DappledFrame& frame = result.last_frame;
    auto describe = [](const char* what, const DappledFrame& f) {
        if (!f.active) {
            std::fprintf(stderr, "%s: no pass (%s)\n", what, f.skipped.c_str());
            return;
        }
        std::fprintf(stderr, "%s: sun map %ux%u, texel %.2f mm, kernel radius up to %.1f texels, method %s (%s)\n",
                     what, f.ls.width, f.ls.height, f.ls.texel * 1e3, f.ls.max_kernel_radius_texels,
                     kernel_method_name(f.method), f.method_reason.c_str());
        if (!f.off_ground.name.empty())
            std::fprintf(stderr, "%s: receivers off the ground: %s\n", what, f.off_ground.name.c_str());
        if (f.texels.rendered || f.texels.kept)
            std::fprintf(stderr, "%s: texels %s\n", what, describe_texels(f.texels).c_str());
        if (f.ls.kernel_capped)
            std::fprintf(stderr,
                         "note: texel coarsened so that no kernel exceeds %.0f texels (low sun: large, soft spots)\n",
                         f.ls.max_kernel_radius_texels);
        if (f.ls.capped)
            std::fprintf(stderr,
                         "note: the sun map reached its size limit; the ground is sampled coarser than asked\n");
    };
    if (request.ground_width) describe("ground map", frame);
    for (size_t k = 0; k < result.view.levels.size(); ++k) {
        char what[64];
        std::snprintf(what, sizeof what, "view level %zu (to %.0f m)", k, result.view.plan[k].distance);
        describe(what, result.view.levels[k]);
    }
    if (const DappledFrame& far = result.view.far; far.active)
        std::fprintf(stderr, "far field (to %.0f m): sun map %ux%u, texel %.0f mm; %s\n", o.far_field, far.ls.width,
                     far.ls.height, far.ls.texel * 1e3,
                     far.skipped.empty() ? (std::to_string(far.casters_drawn) + " instances drawn").c_str()
                                         : far.skipped.c_str());
    std::fprintf(stderr,
                 "transient memory %.1f MiB with aliasing (%.1f MiB without, %.1f MiB live at the busiest pass)\n",
                 double(result.transient_bytes) / (1 << 20), double(result.transient_bytes_unaliased) / (1 << 20),
                 double(result.transient_bytes_live) / (1 << 20));
    const double device_mib = double(vk::memory_allocation_counts().peak_bytes) / (1 << 20);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double rss_mib = double(usage.ru_maxrss) / 1024.0; // Linux: KiB
    std::fprintf(stderr, "start-up %.2f s; device memory %.1f MiB at most; peak RSS %.1f MiB\n", startup_s, device_mib,
                 rss_mib);
    if (request.view_width)
        std::fprintf(stderr, "view: %llu instances, %llu triangles drawn (frustum culled)\n",
                     (unsigned long long)result.view_instances_drawn, (unsigned long long)result.view_triangles_drawn);
    result.profile.set_fact("startup_s", startup_s);
    result.profile.set_fact("device_mib_peak", device_mib);
    result.profile.set_fact("peak_rss_mib", rss_mib);
    if (!o.visibility_out.empty()) {
        write_exr(o.visibility_out, reference ? reference_ground_map(scene, shape, sun, rect, o) : result.ground);
        std::fprintf(stderr, "wrote %s (ground %ux%u over x %.3f..%.3f, z %.3f..%.3f)\n", o.visibility_out.c_str(),
                     o.width, o.height, rect.x0, rect.x1, rect.z0, rect.z1);
    }
    if (!o.image_out.empty()) {
        write_png(o.image_out, o.view_width, o.view_height, result.rgba.data());
        std::fprintf(stderr, "wrote %s\n", o.image_out.c_str());
    }
    if (!o.view_visibility_out.empty()) {
        write_view_exr(o.view_visibility_out, result.view_visibility, result.view_positions);
        std::fprintf(stderr, "wrote %s\n", o.view_visibility_out.c_str());
    }
    if (!o.profile_out.empty()) {
        const std::string method = reference ? "reference" : frame.active ? kernel_method_name(frame.method) : "none";
        result.profile.write_json(o.profile_out, ctx.device_info().name, method);
        std::fprintf(stderr, "wrote %s\n", o.profile_out.c_str());
    }
    if (!o.trace_out.empty()) {
        result.profile.write_chrome_trace(o.trace_out, ctx.device_info().name);
        std::fprintf(stderr, "wrote %s\n", o.trace_out.c_str());
    }
    if (!o.graph_out.empty()) write_text(o.graph_out, result.graph_dot, "--graph-out");
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-render: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) { // the loaders and the upload name what they allocate; this is the rest
        std::fprintf(stderr, "komorebi-render: error: out of host memory (std::bad_alloc)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-render: error: %s\n", e.what());
        return 1;
    }
}
