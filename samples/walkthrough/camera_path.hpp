#pragma once
// Scripted camera paths for --camera-path and --headless: pure functions of the time, so
// a run with a fixed time step gives the same frames every time.

#include "plan/view_footprint.hpp"
#include "scene_setup.hpp"

#include <string>

namespace kmr::walkthrough {

/// A camera at `seconds` into the path, around the canopy `view`.
using CameraPath = Camera (*)(const samples::CanopyView& view, double seconds);

/// The path named `name` ("fixed", "orbit", "walk"), or nullptr.
CameraPath find_camera_path(const std::string& name);

/// "fixed, orbit, walk", for messages.
std::string camera_path_names();

} // namespace kmr::walkthrough
