#pragma once
// The walkthrough's scene and where to look in it: the scene (the sample garden unless
// --scene names another), the canopy whose spots the camera frames, and the local origin.

#include "komorebi/scene/scene.hpp"
#include "scene_setup.hpp"
#include "sun_setup.hpp"

namespace kmr::walkthrough {

class Stage {
  public:
    /// The scene at `scene_path` (samples::load_scene; empty: the sample garden) with the
    /// ground plane as `ground_plane` asks (samples::apply_ground_plane), framed for `sun`
    /// (the camera paths keep this framing).
    Stage(const SunSettings& sun, const std::string& scene_path = "", const std::string& ground_plane = "auto");

    const scene::Scene& scene() const { return scene_; }
    const samples::CanopyView& canopy() const { return canopy_; }
    /// The render origin: the spots' centre, in whole metres.
    glm::dvec3 origin() const { return origin_; }

  private:
    scene::Scene scene_;
    samples::CanopyView canopy_;
    glm::dvec3 origin_{0.0};
};

} // namespace kmr::walkthrough
