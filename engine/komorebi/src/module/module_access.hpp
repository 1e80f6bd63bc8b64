#pragma once
// What our own lit view (engine/harness) reads of a kmr::Module beyond the public API: the
// casters it uploaded, which the harness draws into the view. A host draws its own scene.

#include "casters/gpu_scene.hpp"
#include "komorebi/komorebi.hpp"

namespace kmr {

struct ModuleAccess {
    static const GpuScene& scene(const Module& module);
};

} // namespace kmr
