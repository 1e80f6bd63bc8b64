#pragma once
#include "plan/cascades.hpp"
// komorebi-render's command line, parsed and validated. The contract is fixed (see
// README.md): other tools call it exactly.

#include "komorebi/settings.hpp"
#include "komorebi/sun/shape.hpp"
#include "plan/light_space.hpp"
#include "plan/view_footprint.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kmr::render {

struct RenderOptions {
    std::string scene; ///< empty: the built-in sample garden
    double sun_elevation = 60.0;
    double sun_azimuth = 180.0;
    sun::ShapeDesc shape;                  ///< radius, limb darkening, eclipse or image
    std::optional<GroundRect> ground_rect; ///< unset: fitted to the shadow footprint
    uint32_t width = 1024, height = 1024;  ///< ground map
    uint32_t sun_map_size = 0;             ///< 0: automatic
    std::string method = "auto";
    int separable_rank = 0;                                 ///< 0: from the error budget
    int layers = 4;                                         ///< height slabs for --method layered
    int cascades = CascadeOptions{}.levels;                 ///< sun-map levels of the view, [1, 4]
    double far_field = CascadeOptions{}.far_field_distance; ///< metres the far field reaches (0: none)
    /// on: --frames after the first take the levels the module kept (still wind: all of
    /// them); off: every frame computes every level, as the timings measure.
    bool level_cache = false;
    std::string visibility_out;
    std::string ground_plane = "auto"; ///< on, off, or auto: on unless the scene has its own ground
    std::string view_visibility_out;
    std::string save_scene; ///< write the scene (with any ground plane added) as glTF   ///< the view's V, X, Y, Z, A
                            ///< as OpenEXR
    std::string image_out;
    std::string profile_out;
    std::string trace_out; ///< Chrome trace-event JSON (Perfetto)
    std::string graph_out; ///< DOT dump of the compiled graph
    uint32_t frames = 1;
    bool clock_passes = false;
    uint32_t view_width = 1280, view_height = 720;
    std::optional<Camera> camera; ///< unset: framing the receivers
    std::string display = "srgb"; ///< srgb | gamma (the thesis's y = x^(1/2))
    uint32_t reference_samples = 256;
    bool list_devices = false;
    bool list_methods = false; ///< print the sun-kernel methods as a markdown table and exit
    std::string device;
    bool help = false;
    std::string help_text;
};

/// Parses argv. Throws kmr::InputError naming the option and what it accepts.
RenderOptions parse_render_options(int argc, const char* const* argv);

} // namespace kmr::render
