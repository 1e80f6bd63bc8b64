#pragma once
// The walkthrough's scene and where to look in it: the sample garden, the canopy whose
// spots the camera frames, the local origin, and the shadows' footprint for the sun of
// the moment (recomputed only when the sun moves).

#include "komorebi/scene/scene.hpp"
#include "scene_setup.hpp"
#include "sun_setup.hpp"

namespace kmr::walkthrough {

class Stage {
  public:
    /// The sample garden, framed for `sun` (the camera paths keep this framing).
    explicit Stage(const SunSettings& sun);

    const scene::Scene& scene() const { return scene_; }
    const samples::CanopyView& canopy() const { return canopy_; }
    /// The render origin: the spots' centre, in whole metres.
    glm::dvec3 origin() const { return origin_; }
    /// The ground holding every shadow for the sun at (elevation, azimuth).
    const GroundRect& footprint(double elevation_deg, double azimuth_deg);

  private:
    scene::Scene scene_;
    samples::CanopyView canopy_;
    glm::dvec3 origin_{0.0};
    GroundRect footprint_;
    double footprint_sun_[2] = {1e9, 1e9};
};

} // namespace kmr::walkthrough
