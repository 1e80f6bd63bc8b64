#pragma once
// komorebi-walkthrough's command line, parsed and validated (user errors are
// kmr::InputError, exit code 2).

#include "komorebi/settings.hpp"
#include "komorebi/sun/solar_position.hpp"
#include "plan/view_footprint.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace kmr::walkthrough {

/// The default place and time: Kyoto (35.0116 N, 135.7681 E, UTC+9), 21 June 2024, 10:00.
sun::CivilTime default_time();
sun::Observer default_place();

struct Options {
    uint32_t frames = 0; ///< 0: until the window closes (windowed); 120 headless
    uint32_t width = 1280, height = 720;
    double wind = 1.0;                 ///< wind strength, 0 = still
    std::string camera_path = "fixed"; ///< fixed | orbit | walk (see camera_path.hpp)
    std::string scene;                 ///< glTF file or builtin:NAME; empty: the sample garden
    std::string ground_plane = "auto"; ///< on | off | auto (on unless the scene has its own ground)
    bool level_cache = true;           ///< CascadeOptions::level_cache
    std::array<uint32_t, kMaxLevels> wind_refresh = CascadeOptions{}.wind_refresh; ///< CascadeOptions::wind_refresh
    std::optional<Camera> camera; ///< set: start here (fixed path: stay here)
    bool headless = false;
    std::string out = "walkthrough-out"; ///< headless output folder
    std::string animation;               ///< headless: also write the frames as this animated GIF
    uint32_t animation_fps = 20;         ///< its frame rate (GIF delays are whole centiseconds: 20 fps is exact)
    double time_step = 1.0 / 60.0;       ///< seconds of simulated time per frame (fixed, deterministic)
    sun::CivilTime time = default_time();
    sun::Observer place = default_place();
    std::optional<double> sun_elevation, sun_azimuth; ///< set: fixed sun, no clock
    std::string sun_shape = "disk";                   ///< disk | eclipse | star
    double eclipse_percent = 60.0;                    ///< share of the disk hidden, for eclipse
    KernelMethod method = KernelMethod::Auto;
    uint32_t ground_map = 1024;            ///< ground samples per 10 m at the finest sun-map level
    std::string screenshot_dir = ".";      ///< where F12 / P screenshots go
    std::optional<uint32_t> screenshot_at; ///< take a screenshot at this frame, as F12 would (tests)
    std::string resize_at;                 ///< "F:WxH": resize the window at frame F (tests)
    uint32_t resize_frame = 0, resize_width = 0, resize_height = 0;
    bool require_clean_validation = false;
    bool help = false;
    std::string help_text;
};

/// Parses argv. Throws kmr::InputError naming the option and what it accepts.
Options parse_options(int argc, char** argv);

/// Parses "WxH" with 1 <= W, H <= 8192; throws InputError naming `option`.
void parse_size(const std::string& text, uint32_t& width, uint32_t& height, const char* option);

} // namespace kmr::walkthrough
