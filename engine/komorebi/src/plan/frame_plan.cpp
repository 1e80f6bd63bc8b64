#include "plan/frame_plan.hpp"

#include "plan/cascades.hpp"
#include "plan/choose_method.hpp"
#include "plan/light_space.hpp"

#include <algorithm>

namespace kmr {

namespace {

/// Whether a level's kernel skips the tiles no pixel reads: those that read kernel.tiles'
/// classes (sat, brute, layered); the others compute every texel whatever the marks.
bool kernel_reads_view_marks(KernelMethod run) {
    return run == KernelMethod::Sat || run == KernelMethod::Brute || run == KernelMethod::Layered;
}

} // namespace

uint32_t FramePlan::levels_reused() const {
    return uint32_t(std::count_if(levels.begin(), levels.end(), [](const LevelPlan& l) { return l.reused; }));
}

std::vector<uint32_t> visible_casters(const SceneSummary& scene, const LightSpace& ls) {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < scene.meshes.size(); ++i) {
        const SceneSummary::Mesh& m = scene.meshes[i];
        if (m.casts && light_space_sees(ls, m.bounds, m.moves ? kWindReach : 0.0)) out.push_back(i);
    }
    return out;
}

LevelPlan plan_sun_map(const DappledSettings& s, const sun::Shape& shape, const SceneSummary& scene,
                       const LevelLimits& limits) {
    LevelPlan plan;
    plan.settings = s;
    DappledFrame& frame = plan.frame;
    const sun::SunFrame sun = sun::make_sun_frame(s.sun_elevation_deg, s.sun_azimuth_deg);
    if (!sun.above_horizon() || shape.fully_eclipsed()) { // V = 0, nothing to run
        frame.skipped = sun.above_horizon() ? "the sun is fully eclipsed" : "the sun is at or below the horizon";
        return plan;
    }
    frame.sun = {true, static_cast<float>(shape.visible_fraction()), sun.L};

    MethodQuery query;
    query.requested = s.method;
    query.allow_layered = limits.allow_layered;
    LightSpaceRequest& request = query.light;
    request.sun = sun;
    request.sun_radius_deg = shape.desc().radius_deg;
    request.receivers = s.receivers;
    request.ground_texel = s.ground_texel;
    request.casters = scene.casters;
    request.local_origin = scene.origin;
    request.max_map_size = s.max_sun_map_size;
    request.forced_map_size = s.sun_map_size;
    request.max_kernel_radius = limits.max_kernel_texels;
    request.edge_texels = limits.edge_texels;
    const MethodChoice choice = choose_method(query);
    frame.ls = choice.ls;

    plan.draws = visible_casters(scene, frame.ls);
    if (!s.skip_unneeded) { // every casting mesh, culled or not
        plan.draws.clear();
        for (uint32_t i = 0; i < scene.meshes.size(); ++i)
            if (scene.meshes[i].casts) plan.draws.push_back(i);
    }
    frame.casters_drawn = static_cast<uint32_t>(plan.draws.size());
    for (const SceneSummary::Mesh& m : scene.meshes)
        frame.casters_culled += m.casts ? 1 : 0;
    frame.casters_culled -= frame.casters_drawn;
    if (plan.draws.empty() && s.skip_unneeded) { // nothing can shadow the receivers: V = 1, nothing to run
        frame.uniform_visibility = 1.0f;
        frame.skipped = "no caster between the sun and the receivers";
        return plan;
    }
    frame.active = true;
    frame.method = choice.method;
    frame.method_reason = choice.reason;

    // Every kernel under half a texel: the hard shadow is exact enough. Layered draws its
    // own slabs and keeps them.
    plan.run = frame.method;
    if (s.skip_unneeded && frame.ls.max_kernel_radius_texels < 0.5 && plan.run != KernelMethod::Layered &&
        plan.run != KernelMethod::Hard) {
        frame.skipped = "every kernel is under half a texel: hard visibility, no convolution";
        plan.run = KernelMethod::Hard;
    }
    return plan;
}

FramePlan plan_view(const DappledSettings& settings, const ViewPlanInput& view, const sun::Shape& shape,
                    const SceneSummary& scene, const FramePlan* previous) {
    FramePlan out;
    if (previous) out.kept = previous->kept;
    const sun::SunFrame sun = sun::make_sun_frame(settings.sun_elevation_deg, settings.sun_azimuth_deg);
    out.sun.direction = sun.L;
    if (sun.above_horizon()) {
        const double aspect = double(view.width) / double(view.height);
        CascadeScene shading{sun.L, 0.0, 0.0};
        if (!scene.casters.empty())
            shading.bottom = std::min(0.0, double(scene.casters.min.y)), shading.top = scene.casters.max.y;
        out.cascades = plan_cascades(view.camera, aspect, view.height, settings.ground_texel, shading, view.cascades);
    }
    // A level kept for later frames needs V over its whole map (a later view may read any
    // of it); any other level computes the tiles this view's pixels read only.
    const bool keep_for_later =
        view.can_keep && view.cascades.keep_still_levels && settings.skip_unneeded && settings.wind.still();
    for (const CascadeLevel& level : out.cascades) {
        DappledSettings s = settings;
        s.receivers = level.receivers;
        s.ground_texel = level.ground_texel;
        s.sun_map_size = 0; // each level's texel comes from its footprint
        const size_t k = out.levels.size();
        const std::optional<DappledSettings>& kept = out.kept[k];
        if (view.can_keep && kept && s.skip_unneeded && same_visibility_inputs(*kept, s)) {
            LevelPlan reused;
            reused.settings = s;
            reused.reused = true;
            out.levels.push_back(reused); // its description comes with the kept images
            continue;
        }
        out.levels.push_back(plan_sun_map(
            s, shape, scene, LevelLimits{k == 0, CascadeOptions::kMaxKernelTexels, CascadeOptions::kBlendTexels + 2}));
        LevelPlan& plan = out.levels.back();
        plan.keep = keep_for_later && plan.frame.active;
        if (plan.keep)
            out.kept[k] = s;
        else
            out.kept[k].reset();       // computed anew and not kept: any copy is stale
        if (!plan.frame.sun.up) break; // fully eclipsed: one level says V = 0
    }
    out.mark_tiles = !keep_for_later && settings.skip_unneeded && view.cascades.skip_unseen_tiles;
    if (out.mark_tiles)
        for (LevelPlan& plan : out.levels)
            plan.marked = !plan.reused && plan.frame.active && kernel_reads_view_marks(plan.run);
    // No level: the sun is down (V = 0), or nothing the camera sees lies between the
    // casters' heights (V = 1, sun.up with no level).
    if (out.levels.empty())
        out.sun.up = sun.above_horizon() && !shape.fully_eclipsed();
    else
        out.sun.up = out.levels.front().reused || out.levels.front().frame.sun.up;
    out.sun.scale = out.sun.up ? float(shape.visible_fraction()) : 0.0f;
    return out;
}

} // namespace kmr
