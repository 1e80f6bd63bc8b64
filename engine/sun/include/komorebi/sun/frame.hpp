#pragma once
// The sun's direction and the observer frame it is described in
// (docs/design.md#world-and-sun-direction, docs/design.md#orientation), plus the
// flat-ground spot geometry that tests use as the analytic answer.

#include <glm/glm.hpp>

namespace kmr::sun {

/// Direction toward the sun and the observer's frame looking at it.
/// L points toward the sun; R is the observer's right, horizontal and independent of the
/// elevation (so defined at the zenith); U = R x L is the observer's up (zenith side).
/// (R, U, L) is orthonormal with R x U = -L: like a camera, (right, up, backward) is a
/// right-handed basis.
struct SunFrame {
    glm::dvec3 L{0.0, 1.0, 0.0};  ///< unit vector toward the sun's centre
    glm::dvec3 R{1.0, 0.0, 0.0};  ///< observer's right: (cos a, 0, sin a)
    glm::dvec3 U{0.0, 0.0, -1.0}; ///< observer's up: R x L
    double elevation_deg = 90.0;  ///< degrees above the horizon, as given
    double azimuth_deg = 0.0;     ///< degrees clockwise from north, reduced to [0, 360)

    /// True when the sun's centre is above the horizon (elevation > 0); the module is
    /// skipped (V = 0) otherwise.
    bool above_horizon() const { return elevation_deg > 0.0; }

    /// World direction of the angular offset (dr, du) (tangent-plane units, ~radians):
    /// normalize(L + dr R + du U).
    glm::dvec3 direction(double dr, double du) const;
};

/// Builds the frame for elevation e and azimuth a in degrees:
/// L = (sin a cos e, sin e, -cos a cos e), R = (cos a, 0, sin a), U = R x L.
/// Any finite azimuth is accepted (reduced with fmod in double); elevation must lie in
/// [-90, 90]. Throws kmr::InputError naming "elevation" or "azimuth" otherwise.
SunFrame make_sun_frame(double elevation_deg, double azimuth_deg);

/// Where and how large the spot of a small gap lands on the ground plane y = 0.
struct SpotPrediction {
    glm::dvec3 H{0.0};          ///< horizontal unit vector toward the sun (sin a, 0, -cos a)
    double t = 0.0;             ///< distance gap -> ground along L: h / sin e
    double centre_offset = 0.0; ///< spot centre lies h / tan e from below the gap, along -H
    glm::dvec3 centre{0.0};     ///< spot centre for a gap at (gap.x, h, gap.z)
    double semi_across = 0.0;   ///< ellipse semi-axis along R: t tan(alpha)
    double semi_along = 0.0;    ///< ellipse semi-axis along H: t tan(alpha) / sin e
};

/// Spot geometry for a gap at world position `gap` (height gap.y = h > 0) with the sun
/// of angular radius `radius_deg` in `frame`. Throws kmr::InputError when the sun is not
/// above the horizon or h <= 0.
SpotPrediction predict_spot(const SunFrame& frame, const glm::dvec3& gap, double radius_deg = 0.2666);

} // namespace kmr::sun
