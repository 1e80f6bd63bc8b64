#pragma once
// One frame's plan, on the CPU: for each sun map (a ground map's one, or each cascade level
// of a view) its light space, method, casters and what is skipped or reused, decided before
// any pass is declared. frame/dappled_light.hpp then declares the passes the plan asks for.
// Pure functions of the settings, the view, the sun's shape, the scene's summary and the
// previous frame's plan: tests/komorebi/frame_plan_test.cpp runs them without a device.

#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/view.hpp"
#include "plan/scene_summary.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace kmr {

/// What a view's cascade level changes in a map's plan.
struct LevelLimits {
    bool allow_layered = true; ///< off on a view's coarser levels (choose_method)
    /// The widest kernel in texels the kernel pass evaluates; CascadeOptions::kMaxKernelTexels
    /// on a view's levels.
    double max_kernel_texels = kMaxKernelRadius - 1; // the fractional blend reads r0 + 1
    uint32_t edge_texels = 0;                        ///< a view level's blend band (LightSpaceRequest::edge_texels)
    /// Crowns of cards drawn thinned where the texel is coarser than their cards
    /// (casters/card_lods.hpp); off on a view's finest level, whose sun images need every card.
    bool thin_cards = true;
    /// The far field's map: every caster at its coarsest level of detail (far_casters).
    bool coarsest_detail = false;
    /// A view's level 0: its receivers off the ground may read height slabs
    /// (choose_off_ground); the other levels' and a ground map's never do.
    bool off_ground_slabs = false;
    /// The widest sun image spans at least this many texels (LightSpaceRequest::
    /// min_kernel_texels); 0 on a view's levels, whose texel follows the pixel footprint.
    double min_kernel_texels = kGroundMapKernelTexels;
    /// A view level's stable frame (LightSpaceRequest::stable_extent, CascadeLevel::
    /// stable_extent); 0 for a ground map and the far field, fitted to their rectangles.
    double stable_extent = 0.0;
    /// A sun map thins a crown once its thinned cards stay within this many texels.
    static constexpr double kTexelsPerCard = 2.0;
    /// A ground map's sun images: sampled at a coarse ground texel, a kernel of r texels leaves
    /// V off by ~0.085 / r RMS (whole maple, e 60 and 90; 0.115 / r at e 30) against Embree,
    /// so 8 texels keep a whole tree's map near 0.011-0.014 (docs/design.md, Texel size).
    static constexpr double kGroundMapKernelTexels = 8.0;
};

/// How a view level follows the wind (CascadeOptions::wind_refresh, still_casters_from).
enum class WindUpdate {
    EveryFrame,   ///< computed anew whenever its casters moved (or kept while still)
    EveryKFrames, ///< computed every few frames, staggered, standing in between
    StillCasters, ///< its casters drawn at rest: kept while its window holds
};

/// One sun map of the frame.
struct LevelPlan {
    DappledSettings settings;                        ///< this map's own (a view level's receivers and texel)
    WindUpdate wind_update = WindUpdate::EveryFrame; ///< a view level's policy with wind
    uint32_t wind_refresh = 1;                       ///< frames between its refreshes (EveryKFrames)
    DappledFrame frame;                              ///< without handles; active: its passes are declared
    DrawList draws;                                  ///< the caster instances the sun pass draws
    KernelMethod run = KernelMethod::Auto;           ///< the kernel that runs (hard where every kernel is tiny)
    bool reused = false; ///< kept by an earlier frame and nothing changed: its kept images stand in, no pass
    bool keep = false;   ///< computed over its whole map and kept for later frames
    bool marked = false; ///< its kernel computes only the tiles view_tiles marks as read
};

/// The far field of a view: past its last level, ground receivers take the canopy's mean
/// transmittance along the sun ray, from one coarse sun map of the casters at their coarsest
/// detail (hard: V = T) averaged over blocks of kReduce x kReduce texels. It depends on the
/// sun, the casters and the camera's neighbourhood only (the wind moves leaves centimetres,
/// its texels are metres), so it is computed once and kept until one of them changes.
struct FarFieldPlan {
    static constexpr uint32_t kMapSize = 2048; ///< the far sun map's texels a side
    static constexpr uint32_t kReduce = 4;     ///< its texels a side averaged into one of the far field's
    /// The window is centred on the camera snapped to a grid of this fraction of the reach,
    /// so walking keeps it; it reaches that much further, so the eye stays covered to the reach.
    static constexpr double kRecentreFraction = 0.25;
    bool needed = false; ///< some caster's shadow falls past the last level, within reach
    bool reused = false; ///< kept by an earlier frame and nothing it depends on changed
    LevelPlan map;       ///< the far sun map (map.frame.ls is the field's light space)
};

/// The whole frame.
struct FramePlan {
    SunState sun;
    std::vector<CascadeLevel> cascades; ///< a view's levels, what each is fitted to (empty for a ground map)
    std::vector<LevelPlan> levels;      ///< finest first
    bool mark_tiles = false;            ///< a view: view_tiles runs (some level reads its marks)
    /// A view: the settings each level kept for later frames was computed from (what a later
    /// plan may reuse), carried from plan to plan.
    std::array<std::optional<DappledSettings>, kMaxLevels> kept;
    std::array<double, kMaxLevels> kept_texel{};   ///< each kept level's sun-map texel, metres
    std::array<uint64_t, kMaxLevels> kept_frame{}; ///< the view frame each kept level was computed on
    uint64_t frame = 0; ///< this view's frames planned before this one (CascadeOptions::wind_refresh)
    WindGpu wind;       ///< this frame's wind (the next plan bounds the casters' motion from it)
    FarFieldPlan far;
    /// The settings the kept far field was computed from, carried from plan to plan.
    std::optional<DappledSettings> kept_far;
    uint32_t levels_reused() const;
};

/// The casting instances of `scene` a light space sees (each copy's bounds, plus kWindReach
/// where the wind moves it, culled against the fitted light volume), as runs; with
/// `thin_cards`, crowns of cards at the level of detail the light space's texel asks for.
DrawList visible_casters(const SceneSummary& scene, const LightSpace& ls, bool thin_cards = true);

/// The casting instances of `scene` the far field's light space sees, each at its coarsest
/// level of detail (a surface at the coarsest whose error stays within a texel).
DrawList far_casters(const SceneSummary& scene, const LightSpace& ls);

/// Every casting instance of `scene`.
DrawList every_caster(const SceneSummary& scene);

/// Where a view looks from, for its levels of detail: a copy whose cards are much smaller
/// than a pixel at its distance is drawn thinned.
struct ViewDetail {
    /// A view thins a crown once its cards would still be this many pixels wide: the eye
    /// sees a crown's coverage, not its cards, long before a sun map's kernel does (the sun
    /// maps thin at 2 texels, LevelLimits::thin_cards).
    static constexpr double kPixelsPerCard = 8.0;
    glm::dvec3 eye{0.0};
    double radians_per_pixel = 0.0; ///< 2 tan(fov / 2) / height; 0: full detail everywhere
};

/// The instances of `scene` (casting or not) whose bounds touch the view frustum of
/// `world_to_clip` (Vulkan clip space, z in [0, w], reversed or not; positions in world
/// units), crowns of cards at the level of detail `detail` gives them.
DrawList visible_in_view(const SceneSummary& scene, const glm::dmat4& world_to_clip, const ViewDetail& detail = {});

/// One sun map fitted to `settings.receivers` (a ground map, Module::add_to_graph). Throws
/// kmr::InputError for settings out of range.
LevelPlan plan_sun_map(const DappledSettings& settings, const sun::Shape& shape, const SceneSummary& scene,
                       const LevelLimits& limits = {});

/// What a view's plan needs of the view.
struct ViewPlanInput {
    Camera camera;
    uint32_t width = 1, height = 1; ///< the depth buffer's pixels
    CascadeOptions cascades;
    bool can_keep = true; ///< the caller keeps levels for later frames (Module does)
};

/// The cascades fitted to the view and each level's map. With `previous` (the last view
/// plan of the same module), a level it kept is reused instead of computed where its window
/// did not move, nothing but the wind's time changed, and the wind moved its casters by at
/// most CascadeOptions::cache_motion_texels of its texels since (a still wind: not at all), or
/// while it may lag the wind (CascadeOptions::wind_refresh). A scene whose casters carry no
/// wind data is planned as still whatever settings.wind says: nothing of it can move.
FramePlan plan_view(const DappledSettings& settings, const ViewPlanInput& view, const sun::Shape& shape,
                    const SceneSummary& scene, const FramePlan* previous = nullptr);

} // namespace kmr
