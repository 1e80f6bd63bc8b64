#pragma once
// Helpers the sample programs share: loading the scene, fitting the receivers' rectangle
// to the shadow footprint, and a default camera that frames the canopy and its spots.

#include "komorebi/harness/lighting_pass.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/frame.hpp"
#include "plan/light_space.hpp"

#include <string>

namespace kmr::samples {

/// `--scene builtin:NAME` names a procedural scene (kmr::scene::builtin_scene: garden,
/// forest, glade) instead of a file.
inline constexpr const char* kBuiltinPrefix = "builtin:";

/// The glTF file at `path`, a built-in scene ("builtin:forest"), or the sample garden when
/// `path` is empty. Warnings go to stderr. Throws kmr::InputError for files that cannot be used.
scene::Scene load_scene(const std::string& path);

/// `--ground-plane on|off|auto`: adds the ground plane y = 0 as a receiver when asked
/// (on), or when the scene has no ground of its own (auto; kmr::scene::has_own_ground
/// says how that is decided). Returns whether it was added.
bool apply_ground_plane(scene::Scene& scene, const std::string& mode);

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

/// Where to look to see sun images: the densest canopy's trunk and the middle of the
/// spots it throws on the ground.
struct CanopyView {
    glm::dvec3 tree{0.0};     ///< the canopy's centre on the ground (its trunk)
    glm::dvec3 focus{0.0};    ///< ground point in the middle of its spots (y = 0)
    glm::dvec3 away{1, 0, 0}; ///< horizontal unit vector from the tree to the focus
    double canopy_top = 0.0;
};

/// The canopy view of the leaf mesh with the most triangles (a mesh named ".../leaves",
/// else every caster). With the sun down, the focus sits 2 m south-east of the trunk.
CanopyView canopy_view(const scene::Scene& scene, const sun::SunFrame& sun);

/// Standing at eye height (1.6 m) in the canopy's shade, beside the middle of its spots,
/// looking across the shade and down: the dappled ground (spots ~5 cm) fills the frame.
/// The default camera of both samples for the built-in garden.
Camera close_up_camera(const CanopyView& view);

} // namespace kmr::samples
