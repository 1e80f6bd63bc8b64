#pragma once
// The casters as the wind poses them at one instant, on the CPU: shaders/common/wind.glsl's
// displacement (its amplitudes and frequencies from wind_model.h) mirrored in C++, so that the
// ray-traced reference can be traced through the very leaves a frame at that wind drew and a
// wind frame graded against the truth at its own time. tests/wind checks the mirror against
// the shader vertex by vertex.

#include "komorebi/gpu_types.hpp"
#include "komorebi/scene/scene.hpp"

#include <glm/glm.hpp>

namespace kmr {

/// wind.glsl's wind_displace: the position `p` (relative to the local origin) of a vertex
/// whose branch bends around `pivot`, with weights (branch, flutter, leaf phase), under
/// `wind`, for a copy whose wind phase is `instance_phase` (instance_wind_phase; 0 for a mesh
/// placed once).
glm::vec3 wind_displace(const glm::vec3& p, const glm::vec3& pivot, const glm::vec3& weights, const WindGpu& wind,
                        float instance_phase = 0.0f);

/// `scene` with every casting vertex where the sun pass puts it under `wind`, for a module
/// whose local origin is `origin` (the wind's phases follow local positions). An instanced
/// casting mesh becomes one world-space mesh per copy, each on its own phase; receivers and
/// meshes without wind data are left as they are. Still wind: `scene` unchanged.
scene::Scene posed_in_wind(const scene::Scene& scene, const WindGpu& wind, glm::dvec3 origin);

} // namespace kmr
