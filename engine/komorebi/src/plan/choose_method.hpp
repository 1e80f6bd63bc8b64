#pragma once
// How a frame picks its sun-kernel method and its sun map's texel: one pure function, so
// the reason for `auto`'s choice is read in one place and tested without a device.
//
// auto, in order:
//   1. the map: kernels of a few texels blur leaf edges rasterized at the receivers'
//      density (a small tree's 6-texel kernels: RMSE 0.020, at 10 texels 0.013), so a
//      small crop whose largest kernel is 2-10 texels gets a finer map, at most 2x and
//      while the map stays within 1024 texels; left alone when the map or the kernels are
//      capped, or the size is forced;
//   2. kernels of at most 1 texel: brute (it gathers as few taps as the spans);
//   3. casters whose heights make ground kernels differ by a texel or more (trees,
//      stacked plates): layered, since one mean depth per receiver blurs near and far
//      casters alike (not on the view's coarser cascade levels: MethodQuery::allow_layered);
//   4. otherwise sat: exact row spans for binary shapes, iso-level layers for graded ones.
// A requested method is kept as it is, with the map the receivers ask for.

#include "komorebi/settings.hpp"
#include "plan/light_space.hpp"

#include <string>

namespace kmr {

/// What the choice depends on.
struct MethodQuery {
    KernelMethod requested = KernelMethod::Auto;
    LightSpaceRequest light; ///< the frame's light-space fit, at the receivers' density
    /// False on a view's cascade levels beyond the first: their pixels span 2-15 cm of
    /// ground, and the kernels that layers would tell apart differ by 1-3 texels there, for
    /// several times sat's cost (docs/design.md, "layered"). Rule 3 then gives sat.
    bool allow_layered = true;
};

/// The choice and why.
struct MethodChoice {
    KernelMethod method = KernelMethod::Sat;
    double texel_scale = 1.0; ///< factor (<= 1) applied to light.ground_texel
    LightSpace ls;            ///< the fit with that texel
    std::string reason;
};

/// Kernels up to this many texels ask for a finer map (rule 1), from kAutoRefineFrom up.
constexpr double kAutoMinKernelTexels = 10.0, kAutoRefineFrom = 2.0;
/// A refined map stays within this many texels on its longer side.
constexpr uint32_t kAutoRefinedMapMax = 1024;
/// A stable frame (a view level) is refined for its largest window, the whole cylinder around
/// the eye, within this many texels: the part a view's frustum takes is about half of it, so
/// its map stays near kAutoRefinedMapMax.
constexpr uint32_t kAutoRefinedStableMax = 2 * kAutoRefinedMapMax;
/// Rule 3's threshold: the spread of the casters' ground kernels, in texels.
constexpr double kLayeredFromSpreadTexels = 1.0;

/// Fits the light space (fit_light_space) and chooses as above. Throws kmr::InputError
/// for an invalid request, as fit_light_space does.
MethodChoice choose_method(const MethodQuery& query);

/// How receivers off the ground find V in a map that filters the ground with `resolved`
/// (auto's choice, or `requested` as it is): hard and pcss by their own evaluation at the
/// receiver's height (pcss with its taps); sat, separable, brute and layered by height slabs
/// where `slabs` > 1 (a view's level 0 whose casters' heights need layers: sat per slab is
/// layered), else by a blocker search of 16 + 64 taps, the fall-back the name says.
OffGroundKernel choose_off_ground(KernelMethod requested, KernelMethod resolved, const PcssOptions& pcss, int slabs);

/// Rule 3 alone: whether the casters' heights span ground kernels that differ by at least
/// kLayeredFromSpreadTexels, (h_max - h_min) / sin(e) * tan(alpha) / texel. `reason` gets
/// the spread and the verdict.
bool casters_need_layers(const scene::Bounds& casters, const LightSpace& ls, double sun_radius_deg,
                         std::string* reason = nullptr);

} // namespace kmr
