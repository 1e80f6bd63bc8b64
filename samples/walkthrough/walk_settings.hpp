#pragma once
// What decides a walkthrough frame besides the camera: the sun, the wind and the kernel
// method. The command line sets it, the HUD edits it, both loops turn it into
// DappledSettings the same way.

#include "frame/dappled_light.hpp"
#include "komorebi/settings.hpp"
#include "options.hpp"
#include "sun_setup.hpp"

namespace kmr::walkthrough {

/// ground_map counts samples over this many metres (1024: a finest texel of ~1 cm).
constexpr double kGroundMapMetres = 10.0;

struct WalkSettings {
    SunSettings sun;
    WindSettings wind;
    KernelMethod method = KernelMethod::Auto;
    int layers = 4;             ///< height slabs for the layered method
    int separable_rank = 0;     ///< 0: from the error budget
    uint32_t ground_map = 1024; ///< ground samples per kGroundMapMetres at the finest cascade level
};

/// The settings the command line asks for (the sun position resolved).
WalkSettings settings_from(const Options& options);

/// The module's settings for `receivers` at simulation time `seconds` (wind time wrapped).
DappledSettings dappled_settings(const WalkSettings& settings, double seconds);

/// The view's cascades as the options ask (--level-cache).
CascadeOptions cascade_options(const Options& options);

} // namespace kmr::walkthrough
