#pragma once
// The fixed scenes of the sweep, and the one free parameter each has that sets the kernel
// radius: with the map size forced, a receiver under an occluder at height h sees a kernel
// of r = t tan(alpha) / texel texels, t = h / sin e. Plates keep the real sun
// (alpha = 0.2666 deg) and move the plate to the height that gives the wanted r; the tree
// keeps its height and scales the sun's angular radius instead.

#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/shape.hpp"
#include "plan/light_space.hpp"
#include "sweep.hpp"

#include <string>

namespace kmr::bench {

/// Ground metres per sun-map texel the plate scenes are built for (at e = 90): the
/// receivers' square grows with the map size, so every size sees the same content.
constexpr double kPlateTexel = 0.002;

/// One setting made concrete.
struct Stage {
    scene::Scene scene;
    sun::ShapeDesc shape;     ///< radius_deg included
    GroundRect receivers;     ///< what the light space is fitted to
    GroundRect error_rect;    ///< where the ground map and the reference are compared
    glm::dvec3 origin{0.0};   ///< local origin for the GPU scene
    double key_height = 0;    ///< height of the occluder the radius refers to (metres)
    double radius_texels = 0; ///< the radius the fit gives there (= the wanted one)
    LightSpace ls;            ///< the fit DappledLight will make
};

/// Builds the scene, shape and rectangles of `setting`. `source_dir` is the repository
/// (for samples/assets/sun_star.png). Throws kmr::InputError when the wanted radius cannot
/// be reached at this map size (the sun would exceed 10 degrees, or the plate 500 m).
Stage build_stage(const Setting& setting, const std::string& source_dir);

/// The ground rectangle that holds the shadow of `bounds` for the sun `frame`, plus 5 %.
GroundRect shadow_footprint(const scene::Bounds& bounds, const sun::SunFrame& frame);

} // namespace kmr::bench
