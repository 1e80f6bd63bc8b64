#pragma once
// The view a host hands the module: its camera, how its depth buffer maps back to world
// positions, and the cascades to fit around it.

#include "komorebi/graph/handles.hpp"
#include "komorebi/settings.hpp"

#include <glm/glm.hpp>

namespace kmr {

/// A pinhole camera in world space (y up).
struct Camera {
    glm::dvec3 position{0, 6, 14};
    glm::dvec3 target{0, 0, 0};
    double vertical_fov_deg = 50.0;
};

/// How the host's depth buffer maps to positions.
struct ViewTransform {
    glm::dmat4 view_proj{1.0}; ///< world -> Vulkan clip space (y down, depth in [0, 1])
    bool reversed_z = false;   ///< depth 1 at the near plane, 0 at the far plane (sky)
};

/// The host's view, whichever way its depth buffer reaches the module: the camera, how the
/// depth buffer maps back to world positions, and the cascades to fit around the camera.
struct View {
    Camera camera;
    ViewTransform transform; ///< how the depth buffer maps back to world positions
    CascadeOptions cascades; ///< how many levels, how far
    /// Which of the module's per-camera states this view uses, in [0, kMaxViewSlots): its
    /// kept levels, its plan's history and its buffers. A host drawing several cameras a
    /// frame (split screen, a probe, an editor) gives each its own slot.
    uint32_t slot = 0;
};

/// A view to light per pixel in the host's render graph (Module::add_view_to_graph).
struct ViewRequest : View {
    graph::ImageHandle depth;     ///< the host's depth buffer, sampled by view_visibility
    bool write_positions = false; ///< also write each pixel's world position (ViewFrame::positions)
};

} // namespace kmr
