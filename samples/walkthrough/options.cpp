#include "options.hpp"

#include "animation.hpp"
#include "camera_path.hpp"
#include "komorebi/base/error.hpp"
#include "option_values.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

namespace kmr::walkthrough {

sun::CivilTime default_time() {
    return {2024, 6, 21, 10, 0, 0.0, 9.0};
}

sun::Observer default_place() {
    sun::Observer kyoto;
    kyoto.latitude_deg = 35.0116;
    kyoto.longitude_deg = 135.7681;
    kyoto.height_m = 50.0;
    kyoto.temperature_c = 25.0;
    return kyoto;
}

void parse_size(const std::string& text, uint32_t& width, uint32_t& height, const char* option) {
    unsigned a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%u%c%u%c", &a, &x, &b, &extra) != 3 || x != 'x' || a == 0 || b == 0 || a > 8192 ||
        b > 8192)
        throw InputError(std::string(option) + ": '" + text + "' is not WxH with 1 <= W, H <= 8192");
    width = a, height = b;
}

namespace {

/// "YYYY-MM-DD" into `t`; the values are range-checked by solar_position.
void parse_date(const std::string& text, sun::CivilTime& t) {
    char extra = 0;
    if (std::sscanf(text.c_str(), "%d-%d-%d%c", &t.year, &t.month, &t.day, &extra) != 3)
        throw InputError("--date: '" + text + "' is not YYYY-MM-DD");
}

/// "HH:MM" (or decimal hours) into `t`.
void parse_clock(const std::string& text, sun::CivilTime& t) {
    int h = 0, m = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%d:%d%c", &h, &m, &extra) == 2) {
        t.hour = h, t.minute = m, t.second = 0.0;
        return;
    }
    double hours = 0.0;
    if (std::sscanf(text.c_str(), "%lf%c", &hours, &extra) == 1 && hours >= 0.0 && hours < 24.0) {
        t = sun::at_time_of_day(t, hours);
        return;
    }
    throw InputError("--time: '" + text + "' is not HH:MM or hours in [0, 24)");
}

void check_finite(double v, double lo, double hi, const char* option) {
    if (!std::isfinite(v) || v < lo || v > hi)
        throw InputError(std::string(option) + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
}

} // namespace

Options parse_options(int argc, char** argv) {
    Options o;
    std::string size, date, clock, method = "auto";
    double elevation = NAN, azimuth = NAN;
    std::optional<uint32_t> frames;
    CLI::App app{"komorebi-walkthrough: dappled sunlight under trees, in a window (or headless)"};
    app.add_option("--frames", frames, "exit after N frames (default: when the window closes; 120 headless)");
    app.add_option("--size", size, "window or picture size WxH (default 1280x720)");
    app.add_option("--wind", o.wind, "wind strength, 0 = still (default 1)");
    app.add_option("--camera-path", o.camera_path, "fixed|orbit|walk: scripted camera (default fixed)");
    std::string camera;
    app.add_option("--camera", camera, "X,Y,Z,TX,TY,TZ[,FOV]: start here, eye and target in metres (fixed: stay)");
    app.add_option("--scene", o.scene,
                   ".glb or .gltf scene, or builtin:garden|forest|forest:TREES,SIDE|glade (default: the garden)");
    app.add_option(
        "--ground-plane", o.ground_plane,
        "on|off: draw the ground plane y = 0 as a receiver (default: on unless the scene has its own ground)");
    std::string level_cache = "on";
    app.add_option("--level-cache", level_cache,
                   "on|off: keep the cascade levels for later frames while nothing they show changed (default on)");
    std::string wind_refresh;
    app.add_option("--wind-refresh", wind_refresh,
                   "K0,K1,K2,K3: with wind, compute cascade level k anew every Kk frames, staggered (default " +
                       samples::wind_refresh_text(CascadeOptions{}.wind_refresh) + ")");
    app.add_flag("--headless", o.headless, "no window: fly the camera path, write PNGs, a contact sheet and a profile");
    app.add_option("--out", o.out, "folder for --headless output (default walkthrough-out)");
    app.add_option("--animation", o.animation, "FILE.gif: --headless frames also as a looping animated GIF");
    app.add_option("--animation-fps", o.animation_fps,
                   "frames a second of --animation, [1, 50] (default 20; GIF delays are whole 1/100 s)");
    app.add_option("--time-step", o.time_step, "simulated seconds per frame (default 1/60)");
    app.add_option("--date", date, "YYYY-MM-DD (default 2024-06-21)");
    app.add_option("--time", clock, "local clock HH:MM (default 10:00)");
    app.add_option("--utc-offset", o.time.utc_offset_hours, "time zone, hours east of UTC (default 9)");
    app.add_option("--latitude", o.place.latitude_deg, "degrees north (default 35.0116, Kyoto)");
    app.add_option("--longitude", o.place.longitude_deg, "degrees east (default 135.7681, Kyoto)");
    app.add_option("--sun-elevation", elevation, "fixed sun: degrees above the horizon (overrides the clock)");
    app.add_option("--sun-azimuth", azimuth, "fixed sun: degrees clockwise from north (with --sun-elevation)");
    app.add_option("--sun-shape", o.sun_shape, "disk|eclipse|star (default disk)");
    app.add_option("--eclipse", o.eclipse_percent, "percent of the sun the moon hides, [0, 95] (default 60)");
    const std::string method_help = kernel_method_choices() + ": sun-kernel method (default auto)";
    app.add_option("--method", method, method_help);
    app.add_option("--ground-map", o.ground_map,
                   "ground samples per 10 m at the finest sun-map level (default 1024: ~1 cm)");
    app.add_option("--screenshot-dir", o.screenshot_dir, "where F12 / P screenshots go (default .)");
    app.add_option("--screenshot-at", o.screenshot_at, "take a screenshot at frame F, as F12 would (for tests)");
    app.add_option("--resize-at", o.resize_at, "F:WxH: resize the window at frame F (for tests)");
    app.add_flag("--require-clean-validation", o.require_clean_validation,
                 "exit 1 if the validation layers reported anything");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        o.help = true;
        o.help_text = app.help();
        return o;
    } catch (const CLI::ParseError& e) {
        throw InputError(e.what());
    }
    if (!size.empty()) parse_size(size, o.width, o.height, "--size");
    if (frames) {
        if (*frames == 0) throw InputError("--frames: must be at least 1");
        o.frames = *frames;
    } else if (o.headless) {
        o.frames = 120;
    }
    if (!o.animation.empty()) {
        if (!o.headless) throw InputError("--animation: needs --headless");
        check_animation_path(o.animation);
    }
    if (o.animation_fps < 1 || o.animation_fps > 50) throw InputError("--animation-fps: must lie in [1, 50]");
    check_finite(o.wind, 0.0, 10.0, "--wind");
    check_finite(o.time_step, 1e-4, 10.0, "--time-step");
    if (o.ground_map < 16 || o.ground_map > 4096) throw InputError("--ground-map: must lie in [16, 4096]");
    if (!date.empty()) parse_date(date, o.time);
    if (!clock.empty()) parse_clock(clock, o.time);
    sun::solar_position(o.time, o.place); // validates date, clock, zone and place
    if (std::isnan(elevation) != std::isnan(azimuth)) throw InputError("--sun-elevation and --sun-azimuth go together");
    if (!std::isnan(elevation)) {
        check_finite(elevation, -90.0, 90.0, "--sun-elevation");
        check_finite(azimuth, -1e6, 1e6, "--sun-azimuth");
        o.sun_elevation = elevation, o.sun_azimuth = azimuth;
    }
    o.method = parse_kernel_method(method);
    if (o.sun_shape != "disk" && o.sun_shape != "eclipse" && o.sun_shape != "star")
        throw InputError("--sun-shape: '" + o.sun_shape + "' is not one of disk, eclipse, star");
    check_finite(o.eclipse_percent, 0.0, 95.0, "--eclipse");
    if (!camera.empty()) o.camera = samples::parse_camera("--camera", camera);
    if (o.ground_plane != "auto" && o.ground_plane != "on" && o.ground_plane != "off")
        throw InputError("--ground-plane: '" + o.ground_plane + "' is not on or off");
    o.level_cache = samples::parse_on_off("--level-cache", level_cache);
    if (!wind_refresh.empty()) o.wind_refresh = samples::parse_wind_refresh("--wind-refresh", wind_refresh);
    if (!find_camera_path(o.camera_path))
        throw InputError("--camera-path: '" + o.camera_path + "' is not one of " + camera_path_names());
    if (!o.resize_at.empty()) {
        const size_t colon = o.resize_at.find(':');
        unsigned frame = 0;
        char extra = 0;
        if (colon == std::string::npos ||
            std::sscanf(o.resize_at.substr(0, colon).c_str(), "%u%c", &frame, &extra) != 1)
            throw InputError("--resize-at: expected F:WxH");
        o.resize_frame = frame;
        parse_size(o.resize_at.substr(colon + 1), o.resize_width, o.resize_height, "--resize-at");
    }
    return o;
}

} // namespace kmr::walkthrough
