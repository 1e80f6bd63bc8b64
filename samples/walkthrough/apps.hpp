#pragma once
// The two ways the walkthrough runs. Both return the process exit code.

#include "options.hpp"
#include "sun_setup.hpp"

namespace kmr::walkthrough {

/// The garden in a GLFW window with the HUD, until it closes or --frames frames.
int run_window(const Options& options);

/// No window: flies the camera path for --frames frames with a fixed time step and writes
/// frame_NNNN.png, contact_sheet.png and profile.json into --out.
int run_headless(const Options& options);

} // namespace kmr::walkthrough
