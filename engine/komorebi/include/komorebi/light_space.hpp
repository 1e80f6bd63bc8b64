#pragma once
// The orthographic sun-map frame: a grid of rays along L, one per texel, fitted to the
// receivers that matter plus every caster between them and the sun.
//
// Lateral coordinates (a, b) are metres along R and U (the observer frame of
// sun/frame.hpp) measured from a local origin, and depth d is metres along L (toward the
// sun). Texel (i, j) has its centre at a = a0 + (i + 1/2) s, b = b0 - (j + 1/2) s: columns
// grow toward +R and rows toward -U, so the rasterized sun kernel (row 0 = +U) correlates
// with the map without flips. a0 and b0 are whole multiples of s from the local origin
// (texel snapping), so a moving receiver region never makes the pattern swim.

#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/frame.hpp"

#include <cstdint>
#include <glm/glm.hpp>

namespace kmr {

/// A rectangle on the ground plane y = 0 (metres, x0 < x1, z0 < z1; z0 is the north edge).
struct GroundRect {
    double x0 = -5, z0 = -5, x1 = 5, z1 = 5;
    double width() const { return x1 - x0; }
    double depth() const { return z1 - z0; }
};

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
};

/// The fitted frame.
struct LightSpace {
    glm::dvec3 origin{0.0}; ///< local origin (world)
    glm::dvec3 R{1, 0, 0}, U{0, 0, -1}, L{0, 1, 0};
    double texel = 0.01;                 ///< s, metres per texel (square texels)
    double a0 = 0, b0 = 0;               ///< lateral position of the map's top-left corner
    uint32_t width = 1, height = 1;      ///< texels
    double d_min = 0, d_max = 1;         ///< depth range along L covering receivers and casters
    double max_kernel_radius_texels = 0; ///< t_max tan(alpha) / s over the receivers
    bool capped = false;                 ///< the wanted texel density exceeded max_map_size
    bool kernel_capped = false;          ///< the texel was coarsened to keep kernels <= max_kernel_radius
    uint32_t edge_texels = 0;            ///< LightSpaceRequest::edge_texels

    /// Light coordinates (a, b, d) of a world point.
    glm::dvec3 to_light(const glm::dvec3& world) const;
    /// Continuous texel coordinates (column, row) of lateral (a, b); texel centres at +1/2.
    glm::dvec2 to_texel(double a, double b) const;
    /// World point at lateral (a, b) and depth d.
    glm::dvec3 to_world(double a, double b, double d) const;
    /// Depth along L of the ground point (y = 0) on the ray through lateral (a, b).
    double ground_depth(double a, double b) const;
    /// True when a caster inside `world_bounds` (grown by `margin` metres) can lie on a
    /// ray of the map above the ground: it may shadow a receiver the map was fitted to.
    bool sees(const scene::Bounds& world_bounds, double margin = 0.0) const;
};

/// Fits the sun map to the request: the lateral rectangle covers the receivers' projection
/// grown by the largest kernel radius, the depth range covers receivers and casters; the
/// texel is the ground texel times sin(e) (so low suns keep the ground sampling along the
/// sun's azimuth), clamped so neither side exceeds max_map_size and so that no kernel is
/// wider than max_kernel_radius texels (which overrides forced_map_size). Throws kmr::InputError
/// for a sun at or below the horizon, an empty or inverted rectangle, or a texel <= 0.
LightSpace fit_light_space(const LightSpaceRequest& request);

} // namespace kmr
