#include "render_options.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/harness/sun_image_file.hpp"
#include "option_values.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace kmr::render {

namespace {

void require_finite(const char* option, double v) {
    if (!std::isfinite(v)) throw InputError(std::string(option) + ": must be a finite number");
}

/// An output path whose directory exists and may be written (empty: not asked for).
void require_writable(const char* option, const std::string& path) {
    if (path.empty()) return;
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    const std::string where = dir.empty() ? "." : dir.string();
    std::error_code error;
    if (!std::filesystem::is_directory(where, error) || ::access(where.c_str(), W_OK) != 0 ||
        std::filesystem::is_directory(path, error))
        throw InputError(std::string(option) + ": cannot write '" + path + "' (" +
                         (std::filesystem::is_directory(path, error) ? "it is a directory"
                                                                     : "'" + where + "' is not a writable directory") +
                         ")");
}

void parse_size(const std::string& text, uint32_t& w, uint32_t& h, const char* option, uint32_t max) {
    const size_t x = text.find('x');
    auto one = [&](const std::string& part) -> uint32_t {
        size_t used = 0;
        long v = 0;
        try {
            v = std::stol(part, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != part.size() || v < 1 || v > long(max))
            throw InputError(std::string(option) + ": '" + part + "' is not a whole number in [1, " +
                             std::to_string(max) + "]");
        return static_cast<uint32_t>(v);
    };
    w = one(x == std::string::npos ? text : text.substr(0, x));
    h = x == std::string::npos ? w : one(text.substr(x + 1));
}

} // namespace

RenderOptions parse_render_options(int argc, const char* const* argv) {
    RenderOptions o;
    CLI::App app{"komorebi-render: dappled sunlight under trees, rendered headless"};
    std::string ground_rect, size, eclipse, view_size, camera;
    double radius = o.shape.radius_deg, limb = 0.0;
    std::string sun_image;
    app.add_option(
        "--scene", o.scene,
        ".glb or .gltf scene, or builtin:garden|forest|forest:TREES,SIDE|glade (default: the built-in sample garden)");
    app.add_option("--save-scene", o.save_scene, "write the scene as .glb/.gltf (with any ground plane added)");
    app.add_option("--sun-elevation", o.sun_elevation, "degrees above the horizon, [-90, 90] (default 60)");
    app.add_option("--sun-azimuth", o.sun_azimuth, "degrees clockwise from north (default 180)");
    app.add_option("--sun-radius", radius, "angular radius in degrees, (0, 10] (default 0.2666)");
    app.add_option("--limb-darkening", limb, "limb darkening coefficient u, [0, 1] (default 0)");
    app.add_option("--sun-image", sun_image, "square image of the sun over its 2 alpha square");
    app.add_option("--eclipse", eclipse, "moon offset DX,DY[,RM] in degrees (right, up, radius)");
    app.add_option("--ground-rect", ground_rect, "X0,Z0,X1,Z1 metres (default: the shadow footprint)");
    app.add_option("--size", size, "ground map W[xH] (default 1024)");
    app.add_option("--sun-map-size", o.sun_map_size, "sun-map texels on its longer side (default: automatic)");
    const std::string method_help = kernel_method_choices() + "|reference (default auto)";
    app.add_option("--method", o.method, method_help);
    app.add_option("--separable-rank", o.separable_rank,
                   "rank for --method separable, [1, 8]; 0 = from the error budget");
    app.add_option("--layers", o.layers, "height slabs for --method layered, [1, 8] (4)");
    app.add_option(
        "--ground-plane", o.ground_plane,
        "on|off: draw the ground plane y = 0 as a receiver (default: on unless the scene has its own ground)");
    app.add_option("--cascades", o.cascades, "sun-map levels of the view, [1, 4] (4)");
    std::string level_cache = "off";
    app.add_option("--level-cache", level_cache,
                   "on|off: frames after the first take the cascade levels the module kept (default off: each "
                   "--frames frame computes every level)");
    app.add_option("--far-field", o.far_field,
                   "metres from the eye the far field reaches past the last level (mean canopy shade; 0: none; 400)");
    app.add_option("--visibility-out", o.visibility_out, "ground visibility map, OpenEXR");
    app.add_option("--image-out", o.image_out, "rendered view, PNG");
    app.add_option("--view-visibility-out", o.view_visibility_out,
                   "the view's visibility per pixel (before n.L) and world positions: OpenEXR V, X, Y, Z, A");
    app.add_option("--profile-out", o.profile_out, "frame-time profile, JSON");
    app.add_option("--trace-out", o.trace_out, "per-pass GPU and CPU frame times as a Chrome trace (Perfetto)");
    app.add_flag("--clock-passes", o.clock_passes,
                 "time each pass by the CPU clock, one submission a pass (lavapipe's timestamps miss compute)");
    app.add_option("--graph-out", o.graph_out, "compiled render graph, Graphviz DOT");
    app.add_option("--frames", o.frames, "render the frame N times for timing (default 1)");
    app.add_option("--view-size", view_size, "rendered view WxH (default 1280x720)");
    app.add_option("--camera", camera, "X,Y,Z,TX,TY,TZ[,FOV]: eye, target (metres) and vertical field of view");
    app.add_option("--display", o.display, "srgb|gamma: display curve (gamma = the thesis's y = x^(1/2))");
    app.add_option("--reference-samples", o.reference_samples, "sun samples per receiver for --method reference");
    app.add_flag("--list-devices", o.list_devices, "list Vulkan devices and exit");
    app.add_flag("--list-methods", o.list_methods, "list the sun-kernel methods (a markdown table) and exit");
    app.add_option("--device", o.device, "Vulkan device index or name substring");
    app.set_help_flag("-h,--help", "print this help");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        o.help = true;
        o.help_text = app.help();
        return o;
    } catch (const CLI::ParseError& e) {
        throw InputError(e.what());
    }

    require_finite("--sun-elevation", o.sun_elevation);
    require_finite("--sun-azimuth", o.sun_azimuth);
    if (o.sun_elevation < -90 || o.sun_elevation > 90)
        throw InputError("--sun-elevation: " + std::to_string(o.sun_elevation) + " is outside [-90, 90]");
    o.shape.radius_deg = radius;
    o.shape.limb_u = limb;
    o.shape.kind = limb > 0 ? sun::ShapeKind::LimbDarkened : sun::ShapeKind::Disk;
    if (!eclipse.empty()) {
        if (!sun_image.empty()) throw InputError("--eclipse and --sun-image exclude each other");
        std::vector<double> e = samples::parse_numbers("--eclipse", eclipse, 2, 3);
        o.shape.kind = sun::ShapeKind::Eclipse;
        o.shape.moon_dx_deg = e[0];
        o.shape.moon_dy_deg = e[1];
        if (e.size() == 3) o.shape.moon_radius_deg = e[2];
    }
    if (!sun_image.empty()) {
        o.shape.kind = sun::ShapeKind::Image;
        o.shape.image = kmr::load_sun_image(sun_image);
    }
    if (!ground_rect.empty()) {
        std::vector<double> r = samples::parse_numbers("--ground-rect", ground_rect, 4, 4);
        if (!(r[2] > r[0]) || !(r[3] > r[1]))
            throw InputError("--ground-rect: need X0 < X1 and Z0 < Z1, got '" + ground_rect + "'");
        o.ground_rect = GroundRect{r[0], r[1], r[2], r[3]};
    }
    if (!camera.empty()) o.camera = samples::parse_camera("--camera", camera);
    if (!size.empty()) parse_size(size, o.width, o.height, "--size", 16384);
    if (!view_size.empty()) parse_size(view_size, o.view_width, o.view_height, "--view-size", 8192);
    if (o.frames < 1 || o.frames > 100000) throw InputError("--frames: must be in [1, 100000]");
    if (o.sun_map_size > 16384) throw InputError("--sun-map-size: must be at most 16384");
    if (o.display != "srgb" && o.display != "gamma")
        throw InputError("--display: '" + o.display + "' is not srgb or gamma");
    if (o.reference_samples < 1 || o.reference_samples > 65536)
        throw InputError("--reference-samples: must be in [1, 65536]");
    if (o.separable_rank < 0 || o.separable_rank > 8)
        throw InputError("--separable-rank: must be in [0, 8] (0 = from the error budget), got " +
                         std::to_string(o.separable_rank));
    if (o.layers < 1 || o.layers > 8) throw InputError("--layers: must be in [1, 8], got " + std::to_string(o.layers));
    if (o.cascades < 1 || o.cascades > CascadeOptions::kMaxLevels)
        throw InputError("--cascades: must be in [1, " + std::to_string(CascadeOptions::kMaxLevels) + "], got " +
                         std::to_string(o.cascades));
    if (!(o.far_field >= 0.0) || !std::isfinite(o.far_field))
        throw InputError("--far-field: must be >= 0 metres (0: none), got " + std::to_string(o.far_field));
    o.level_cache = samples::parse_on_off("--level-cache", level_cache);
    if (o.method != "reference") parse_kernel_method(o.method); // validates the name
    if (o.ground_plane != "auto" && o.ground_plane != "on" && o.ground_plane != "off")
        throw InputError("--ground-plane: '" + o.ground_plane + "' is not on or off");
    // Fail before minutes of rendering, not after.
    for (const auto& [option, path] : {std::pair<const char*, const std::string&>{"--visibility-out", o.visibility_out},
                                       {"--view-visibility-out", o.view_visibility_out},
                                       {"--image-out", o.image_out},
                                       {"--profile-out", o.profile_out},
                                       {"--trace-out", o.trace_out},
                                       {"--graph-out", o.graph_out},
                                       {"--save-scene", o.save_scene}})
        require_writable(option, path);
    return o;
}

} // namespace kmr::render
