#pragma once
// Camera-centred cascades of the sun map: N nested levels, each fitted to the ground the
// camera sees within its distance, with a texel chosen from the pixel footprint it serves.
//
// Level k holds every surface seen within far_k metres of the eye (its light columns: a
// table top or a trunk as well as the ground under them), so a pixel finds
// its finest level by testing them in order (the view pass blends across each boundary).
// Distances grow geometrically from `first_distance` to `max_distance`; the texel is the
// larger of DappledSettings::ground_texel (the finest worth resolving: sun images under a
// few metres of canopy are a few centimetres across) and the pixel footprint (across the
// view) at the level's far edge, so every level costs about the same number of texels. The receiver
// rectangles snap outward to a grid of 32 texels: a camera moving by centimetres keeps
// every level's window, and texel snapping in the fit keeps the pattern still when it moves.

#include "komorebi/camera.hpp"
#include "komorebi/light_space.hpp"

#include <cstdint>
#include <vector>

namespace kmr {

struct CascadeOptions {
    static constexpr int kMaxLevels = 4;
    /// The widest kernel a level's map may hold, in its texels: a level whose pixel
    /// footprint would give wider kernels (a low sun: the light texel is the ground texel x
    /// sin e, the canopy tens of metres along the rays) gets a coarser texel instead. At 24
    /// the narrowest sun images (the canopy's bottom, a third of its top's distance) keep a
    /// radius of ~8 texels, enough for a crescent, and a 15 degree sun's maps shrink ~8x.
    static constexpr double kMaxKernelTexels = 24.0;
    /// Texels over which a level fades into the next coarser one (view_visibility), in a
    /// band each level's map adds around its receivers, so the level holds all of them at
    /// full weight: at a low sun a band inside would reach metres into the ground it serves
    /// (its texels stretch 1/sin e along the azimuth there).
    static constexpr uint32_t kBlendTexels = 16;
    /// 4 levels: at eye level (1.6 m) with a 50 degree field of view, level 0 (6 m) holds the
    /// ground where sun images span several pixels; each further level doubles to triples
    /// the distance at half the pixel footprint, and the last reaches max_distance.
    int levels = 4;
    double first_distance = 6.0; ///< metres from the eye that level 0 covers
    double max_distance = 100.0; ///< metres the last level covers; beyond it V = 1
    /// With still wind, keep each level's images for later frames (kmr::Module's LevelReuse),
    /// so a still view reruns only the per-pixel pass. A kept level computes V over its
    /// whole map (a later view may read any of it); a level not kept computes only the
    /// tiles this view reads (ViewTilesPass). Off for hosts whose frames never repeat.
    bool keep_still_levels = true;
    /// A level not kept computes V only on the tiles whose texels the view's ground pixels
    /// read (ViewTilesPass): the mask is the same. Turn it off when a forward shader reads
    /// the cascades (komorebi_cascades.glsl) at ground positions the depth buffer handed to
    /// the module does not show (another camera, ground drawn after that depth).
    bool skip_unseen_tiles = true;
};

/// One level: the receivers it serves and the ground texel it is fitted with.
struct CascadeLevel {
    GroundRect receivers;
    double ground_texel = 0.01; ///< metres per ground sample
    double distance = 0.0;      ///< metres from the eye it covers
};

/// What the sun and the scene add to the plan: the sun direction (toward the sun, L.y > 0)
/// and the heights between which receivers can be shaded (the casters' vertical extent).
struct CascadeScene {
    glm::dvec3 sun_direction{0, 1, 0};
    double bottom = 0.0, top = 10.0;
};

/// The levels for `camera` with a view of `view_height` pixels and aspect `aspect`, each
/// fitted to the light footprint of what it sees (view_light_footprint); fewer than
/// options.levels when the camera sees nothing within the casters' heights (none at all:
/// empty). Throws kmr::InputError for options out of range or a non-positive texel.
std::vector<CascadeLevel> plan_cascades(const Camera& camera, double aspect, uint32_t view_height,
                                        double finest_ground_texel, const CascadeScene& scene,
                                        const CascadeOptions& options = {});

} // namespace kmr
