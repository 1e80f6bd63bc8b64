#pragma once
// The fit of the orthographic sun-map frame (kmr::LightSpace, results.hpp): a grid of rays
// along L, one per texel, fitted to the receivers that matter plus every caster between them
// and the sun.
//
// Lateral coordinates (a, b) are metres along R and U (the observer frame of
// sun/frame.hpp) measured from a local origin, and depth d is metres along L (toward the
// sun). Texel (i, j) has its centre at a = a0 + (i + 1/2) s, b = b0 - (j + 1/2) s: columns
// grow toward +R and rows toward -U, so the rasterized sun kernel (row 0 = +U) correlates
// with the map without flips. a0 and b0 are whole multiples of s from the local origin
// (texel snapping), so a moving receiver region never makes the pattern swim.

#include "komorebi/gpu_types.hpp"
#include "komorebi/results.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/frame.hpp"

#include <cstdint>
#include <glm/glm.hpp>

namespace kmr {

/// What the fit needs to know.
struct LightSpaceRequest {
    sun::SunFrame sun;
    double sun_radius_deg = 0.2666;
    GroundRect receivers;         ///< ground region whose visibility is wanted
    double ground_texel = 0.01;   ///< wanted ground sampling, metres per pixel
    scene::Bounds casters;        ///< world bounds of every caster
    glm::dvec3 local_origin{0.0}; ///< render relative to this (large worlds); y ignored
    uint32_t max_map_size = 4096; ///< cap on either side of the map
    uint32_t forced_map_size =
        0; ///< non-zero: this many texels on the longer side (one more where snapping to whole texels needs it)
    /// Largest kernel radius (texels) the kernel pass can evaluate exactly; the texel is
    /// coarsened so that no receiver needs more (very low suns: spots are large and soft).
    double max_kernel_radius = 126.0;
    /// Texels added on every side beyond the kernels' margin: a view's cascade level fades
    /// into the next over a band there, outside the receivers it must serve.
    uint32_t edge_texels = 0;
    /// Non-zero: where the widest sun image (the kernel of the farthest caster) spans at least
    /// one texel at the ground's sampling, the texel is made fine enough that it spans this
    /// many: the sun images a ground map samples are resolved by the sun map, not by the map's
    /// own pixels (LevelLimits::kGroundMapKernelTexels).
    double min_kernel_texels = 0.0;
    /// Non-zero: a view level's stable frame (CascadeLevel::stable_extent, metres on the longer
    /// side of the largest window the level can have, whatever the camera's position and
    /// direction). Nothing of the frame then depends on the receivers of the moment but the
    /// window's position: the texel's caps come from this extent and from the casters' height
    /// (never from the window's depth range), the corner snaps to whole tiles
    /// (kStableSnapTexels) and the depth range to whole kStableDepthStep metres, so a moving
    /// camera keeps every texel's content where it is in the world.
    double stable_extent = 0.0;
};

/// A stable frame's corner lies on a world-fixed grid of this many texels (the kernel's
/// 8 x 8 tiles, so their classes are the world's too).
constexpr double kStableSnapTexels = 8.0;
/// A stable frame's depth range starts and ends on whole multiples of this many metres.
constexpr double kStableDepthStep = 1.0;

/// True when a caster inside `world_bounds` (grown by `margin` metres) can lie on a ray of
/// `ls` above the ground: it may shadow a receiver the map was fitted to.
bool light_space_sees(const LightSpace& ls, const scene::Bounds& world_bounds, double margin = 0.0);

/// Packs the light space in float; positions on the GPU are relative to ls.origin.
inline LightSpaceGpu pack(const LightSpace& ls) {
    return {glm::vec4(glm::vec3(ls.R), float(ls.a0)), glm::vec4(glm::vec3(ls.U), float(ls.b0)),
            glm::vec4(glm::vec3(ls.L), float(ls.texel)),
            glm::vec4(float(ls.width), float(ls.height), float(ls.d_min), float(ls.d_max - ls.d_min))};
}

/// Fits the sun map to the request: the lateral rectangle covers the receivers' projection
/// grown by the largest kernel radius, the depth range covers receivers and casters; the
/// texel is the ground texel times sin(e) (so low suns keep the ground sampling along the
/// sun's azimuth) or finer where min_kernel_texels asks for it, clamped so neither side
/// exceeds max_map_size and so that no kernel is
/// wider than max_kernel_radius texels (which overrides forced_map_size). Throws kmr::InputError
/// for a sun at or below the horizon, an empty or inverted rectangle, or a texel <= 0.
LightSpace fit_light_space(const LightSpaceRequest& request);

} // namespace kmr
