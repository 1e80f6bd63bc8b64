#pragma once
// Helpers the sample programs share: loading the scene, fitting the receivers' rectangle
// to the shadow footprint, and a default camera that frames the canopy and its spots.

#include <string>

#include "komorebi/lighting_pass.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/frame.hpp"

namespace kmr::samples {

/// The glTF file at `path`, or the built-in sample garden when `path` is empty. Warnings
/// go to stderr. Throws kmr::InputError for files that cannot be used.
scene::Scene load_scene(const std::string& path);

/// Bounds of the casters that stand above the ground (y > 1 mm): the ground plane itself
/// shadows nothing.
scene::Bounds raised_caster_bounds(const scene::Scene& scene);

/// The ground rectangle that holds every shadow the raised casters throw for `sun`: the
/// casters' box projected along -L onto y = 0, joined with its own footprint, plus a 5 %
/// margin. A scene without raised casters gives its ground bounds (or +-5 m).
GroundRect shadow_footprint(const scene::Scene& scene, const sun::SunFrame& sun);

/// A camera south-east of the rectangle's centre, looking down at it from above the
/// canopy's height.
Camera default_camera(const GroundRect& rect, const scene::Bounds& casters);

} // namespace kmr::samples
