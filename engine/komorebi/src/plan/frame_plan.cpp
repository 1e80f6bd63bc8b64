#include "plan/frame_plan.hpp"

#include "plan/cascades.hpp"
#include "plan/choose_method.hpp"
#include "plan/light_space.hpp"
#include "plan/slabs.hpp"
#include "plan/wind_motion.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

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

namespace {

/// The level of detail a copy is drawn at, from its mesh and its world bounds.
using LodRule = std::function<uint32_t(const SceneSummary::Mesh&, const scene::Bounds&)>;

uint32_t full_detail(const SceneSummary::Mesh&, const scene::Bounds&) {
    return 0;
}

/// The runs of `scene`'s instances of the meshes `wanted` that `sees` keeps (the mesh's
/// whole bounds first, then each instance's), each at the level of detail `lod` gives.
DrawList cull_instances(const SceneSummary& scene, const std::function<bool(const SceneSummary::Mesh&)>& wanted,
                        const std::function<bool(const scene::Bounds&, double margin)>& sees,
                        const LodRule& lod = full_detail) {
    DrawList out;
    const auto add = [&](uint32_t draw, uint32_t instance, const SceneSummary::Mesh& m, const scene::Bounds& b) {
        const uint32_t level = m.lods > 1 ? std::min(lod(m, b), m.lods - 1) : 0;
        DrawRun* last = out.runs.empty() ? nullptr : &out.runs.back();
        if (last && last->draw == draw && last->lod == level && last->first_instance + last->instance_count == instance)
            ++last->instance_count;
        else
            out.runs.push_back({draw, instance, 1, level});
        ++out.instances;
        out.triangles += m.lod_triangles[level];
    };
    for (uint32_t i = 0; i < scene.meshes.size(); ++i) {
        const SceneSummary::Mesh& m = scene.meshes[i];
        const double margin = m.moves ? kWindReach : 0.0;
        if (!wanted(m) || !sees(m.bounds, margin)) continue;
        if (m.instances.empty()) {
            add(i, m.first_instance, m, m.bounds);
            continue;
        }
        for (uint32_t k = 0; k < m.instances.size(); ++k)
            if (sees(m.instances[k], margin)) add(i, m.first_instance + k, m, m.instances[k]);
    }
    return out;
}

} // namespace

DrawList every_caster(const SceneSummary& scene) {
    return cull_instances(
        scene, [](const SceneSummary::Mesh& m) { return m.casts; }, [](const scene::Bounds&, double) { return true; });
}

DrawList visible_casters(const SceneSummary& scene, const LightSpace& ls, bool thin_cards) {
    return cull_instances(
        scene, [](const SceneSummary::Mesh& m) { return m.casts; },
        [&](const scene::Bounds& b, double margin) { return light_space_sees(ls, b, margin); },
        [&](const SceneSummary::Mesh& m, const scene::Bounds&) {
            // Surfaces keep full detail in the sun maps: their shadows' edges are the sun images' edges.
            return thin_cards && m.card_side > 0.0f ? card_lod_for(m.card_side, ls.texel, LevelLimits::kTexelsPerCard)
                                                    : 0u;
        });
}

DrawList far_casters(const SceneSummary& scene, const LightSpace& ls) {
    return cull_instances(
        scene, [](const SceneSummary::Mesh& m) { return m.casts; },
        [&](const scene::Bounds& b, double margin) { return light_space_sees(ls, b, margin); },
        [&](const SceneSummary::Mesh& m, const scene::Bounds&) {
            if (m.card_side > 0.0f) return m.lods - 1;
            uint32_t level = 0;
            while (level + 1 < m.lods && m.surface_error[level + 1] <= ls.texel)
                ++level;
            return level;
        });
}

DrawList visible_in_view(const SceneSummary& scene, const glm::dmat4& world_to_clip, const ViewDetail& detail) {
    // A box is outside when all eight corners lie beyond one clip plane (Gribb-Hartmann,
    // conservative: a box across a frustum corner may be kept).
    return cull_instances(
        scene, [](const SceneSummary::Mesh&) { return true; },
        [&](const scene::Bounds& b, double margin) {
            if (b.empty()) return false;
            glm::dvec4 clip[8];
            for (int c = 0; c < 8; ++c)
                clip[c] = world_to_clip * glm::dvec4(c & 1 ? b.max.x + margin : b.min.x - margin,
                                                     c & 2 ? b.max.y + margin : b.min.y - margin,
                                                     c & 4 ? b.max.z + margin : b.min.z - margin, 1.0);
            for (int axis = 0; axis < 3; ++axis)
                for (double side : {-1.0, 1.0}) {
                    // x, y in [-w, w]; z in [0, w] (Vulkan); side -1 on z tests z < 0.
                    bool all_out = true;
                    for (const glm::dvec4& p : clip)
                        all_out = all_out && (axis == 2 ? (side < 0 ? p.z < 0.0 : p.z > p.w) : side * p[axis] > p.w);
                    if (all_out) return false;
                }
            return true;
        },
        [&](const SceneSummary::Mesh& m, const scene::Bounds& b) {
            // A pixel's footprint at the copy's nearest point.
            const glm::dvec3 nearest = glm::clamp(detail.eye, glm::dvec3(b.min), glm::dvec3(b.max));
            const double pixel = glm::distance(detail.eye, nearest) * detail.radians_per_pixel;
            if (m.card_side > 0.0f) return card_lod_for(m.card_side, pixel, ViewDetail::kPixelsPerCard);
            uint32_t level = 0; // the coarsest surface level whose error stays under a pixel
            while (level + 1 < m.lods && m.surface_error[level + 1] <= pixel)
                ++level;
            return level;
        });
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
    request.min_kernel_texels = limits.min_kernel_texels;
    request.stable_extent = limits.stable_extent;
    const MethodChoice choice = choose_method(query);
    frame.ls = choice.ls;

    // Without skip_unneeded, every casting copy, culled or not.
    plan.draws = limits.coarsest_detail ? far_casters(scene, frame.ls)
                 : s.skip_unneeded      ? visible_casters(scene, frame.ls, limits.thin_cards && s.thin_card_crowns)
                                        : every_caster(scene);
    frame.casters_drawn = static_cast<uint32_t>(plan.draws.instances);
    frame.triangles_drawn = plan.draws.triangles;
    for (const SceneSummary::Mesh& m : scene.meshes)
        frame.casters_culled += m.casts ? m.copies() : 0;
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
    // Height slabs for receivers off the ground: layered draws them anyway; the other
    // filters where the casters' heights need layers.
    const bool slabs =
        limits.off_ground_slabs && (frame.method == KernelMethod::Layered ||
                                    casters_need_layers(scene.casters, frame.ls, shape.desc().radius_deg));
    if (slabs) frame.slab_plan = plan_slabs(scene.casters, s.layers);
    frame.off_ground = choose_off_ground(s.method, frame.method, s.pcss, slabs ? frame.slab_plan.count : 1);
    return plan;
}

namespace {

/// The ground rectangle a caster's shadow may fall on: its base and its top's shadow along
/// the sun (toward_sun.y > 0), widened by the wind's reach.
GroundRect shadow_rect(const scene::Bounds& b, const glm::dvec3& toward_sun, double margin) {
    const double run = std::max(0.0, double(b.max.y)) / toward_sun.y; // metres along the ground per metre up
    const double dx = -toward_sun.x * run, dz = -toward_sun.z * run;
    return {std::min(double(b.min.x), b.min.x + dx) - margin, std::min(double(b.min.z), b.min.z + dz) - margin,
            std::max(double(b.max.x), b.max.x + dx) + margin, std::max(double(b.max.z), b.max.z + dz) + margin};
}

bool contains(const GroundRect& outer, const GroundRect& inner) {
    return inner.x0 >= outer.x0 && inner.z0 >= outer.z0 && inner.x1 <= outer.x1 && inner.z1 <= outer.z1;
}

/// Whether a caster's shadow `rect` may shade ground the far field serves: ground the view
/// sees past the last level (whose receivers `last` hold all it sees nearer than
/// `near` metres from the eye), within `reach`.
bool shades_far_ground(const GroundRect& rect, const GroundRect& last, const glm::dvec2& eye, double near,
                       double reach) {
    if (contains(last, rect)) return false;
    const double dx = std::max({rect.x0 - eye.x, 0.0, eye.x - rect.x1});
    const double dz = std::max({rect.z0 - eye.y, 0.0, eye.y - rect.z1});
    const double fx = std::max(std::abs(rect.x0 - eye.x), std::abs(rect.x1 - eye.x));
    const double fz = std::max(std::abs(rect.z0 - eye.y), std::abs(rect.z1 - eye.y));
    return std::hypot(fx, fz) > near && std::hypot(dx, dz) < reach;
}

/// Whether some caster's shadow shades ground the far field serves (shades_far_ground). A
/// caster no higher than the sun rasters' kMinCasterHeight (a ground plane) shades nothing.
bool shadows_past(const SceneSummary& scene, const GroundRect& last, const glm::dvec2& eye, double near, double reach,
                  const glm::dvec3& toward_sun) {
    constexpr double kMinCasterHeight = 1e-3; // shaders/common/caster_opacity.glsl
    for (const SceneSummary::Mesh& m : scene.meshes) {
        if (!m.casts || m.bounds.max.y <= kMinCasterHeight) continue;
        const double margin = m.moves ? kWindReach : 0.0;
        if (!shades_far_ground(shadow_rect(m.bounds, toward_sun, margin), last, eye, near, reach)) continue;
        if (m.instances.empty()) return true;
        for (const scene::Bounds& b : m.instances)
            if (shades_far_ground(shadow_rect(b, toward_sun, margin), last, eye, near, reach)) return true;
    }
    return false;
}

/// The far field's plan: its window centred on the camera (snapped), reused when the one
/// kept was made from the same settings.
void plan_far_field(FramePlan& out, const DappledSettings& settings, const ViewPlanInput& view, const sun::Shape& shape,
                    const SceneSummary& scene, const glm::dvec3& toward_sun) {
    const double reach = view.cascades.far_field_distance;
    // The last level holds what the view sees to max_distance, fading out over its blend band.
    const double near = 0.9 * view.cascades.max_distance;
    const glm::dvec2 eye(view.camera.position.x, view.camera.position.z);
    if (out.cascades.empty() || out.levels.empty() || reach <= view.cascades.max_distance || !out.sun.up ||
        !shadows_past(scene, out.cascades.back().receivers, eye, near, reach, toward_sun)) {
        out.kept_far.reset(); // not drawn: the next frame that needs it computes it anew
        return;
    }
    const double step = reach * FarFieldPlan::kRecentreFraction, half = reach + step;
    const double cx = std::round(view.camera.position.x / step) * step;
    const double cz = std::round(view.camera.position.z / step) * step;
    DappledSettings s = settings;
    s.receivers = {cx - half, cz - half, cx + half, cz + half};
    s.method = KernelMethod::Hard; // V = T, averaged afterwards: the statistic, not the sun images
    s.sun_map_size = FarFieldPlan::kMapSize;
    s.ground_texel = 2.0 * half / FarFieldPlan::kMapSize;
    s.wind = {}; // drawn at rest (the wind moves leaves centimetres; its texels are metres)
    out.far.needed = true;
    if (out.kept_far && *out.kept_far == s) {
        out.far.reused = true;
        out.far.map.settings = s;
        return;
    }
    LevelLimits limits;
    limits.allow_layered = false;
    limits.coarsest_detail = true;
    limits.min_kernel_texels = 0.0; // its texel is the statistic's, forced
    out.far.map = plan_sun_map(s, shape, scene, limits);
    out.far.needed = out.far.map.frame.active;
    if (out.far.needed)
        out.kept_far = s;
    else
        out.kept_far.reset();
}

/// True when `a` and `b` give the same visibility for casters at the same positions: the wind
/// may differ in its time alone (how far that moved the casters is the caller's to bound).
bool same_inputs_but_wind_time(DappledSettings a, DappledSettings b) {
    a.wind.time_gust.x = b.wind.time_gust.x = 0.0f;
    return same_visibility_inputs(a, b);
}

} // namespace

FramePlan plan_view(const DappledSettings& requested, const ViewPlanInput& view, const sun::Shape& shape,
                    const SceneSummary& scene, const FramePlan* previous) {
    // Casters without wind data cannot move: whatever the wind's strength, the frame is a still
    // one, and its levels are kept and taken as still levels are.
    DappledSettings settings = requested;
    if (std::none_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const SceneSummary::Mesh& m) { return m.casts && m.moves; }))
        settings.wind = {};
    FramePlan out;
    if (previous) {
        out.kept = previous->kept, out.kept_texel = previous->kept_texel, out.kept_frame = previous->kept_frame;
        out.kept_far = previous->kept_far;
        out.frame = previous->frame + 1;
    }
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
    // of it); any other level computes the tiles this view's pixels read only. With wind a
    // level is kept where the casters' motion over a frame like the last one stays within
    // view.cascades.cache_motion_texels of its texels, so the next frame can take it.
    out.wind = settings.wind;
    const bool may_keep = view.can_keep && view.cascades.level_cache && settings.skip_unneeded;
    const double frame_motion = settings.wind.still() ? 0.0
                                : previous            ? wind_motion_bound(previous->wind, settings.wind)
                                                      : HUGE_VAL;
    for (const CascadeLevel& level : out.cascades) {
        DappledSettings s = settings;
        s.receivers = level.receivers;
        s.ground_texel = level.ground_texel;
        s.sun_map_size = 0; // each level's texel comes from its footprint
        const size_t k = out.levels.size();
        // The level's policy with wind: casters at rest (then still), or refreshed every few
        // frames, level k on the frames where (frame + k) is a multiple of its period.
        WindUpdate update = WindUpdate::EveryFrame;
        const uint32_t refresh = view.cascades.wind_refresh[k];
        if (int(k) >= view.cascades.still_casters_from) {
            update = WindUpdate::StillCasters;
            s.wind = {};
        } else if (refresh > 1) {
            update = WindUpdate::EveryKFrames;
        }
        const bool lagging = update == WindUpdate::EveryKFrames && !s.wind.still();
        const bool due = (out.frame + k) % refresh == 0;
        const std::optional<DappledSettings>& kept = out.kept[k];
        const bool close_enough =
            kept && (wind_motion_bound(kept->wind, s.wind) <= view.cascades.cache_motion_texels * out.kept_texel[k] ||
                     (lagging && !due && out.frame - out.kept_frame[k] < refresh));
        if (may_keep && kept && same_inputs_but_wind_time(*kept, s) && close_enough) {
            LevelPlan reused;
            reused.settings = s;
            reused.reused = true;
            reused.wind_update = update;
            reused.wind_refresh = refresh;
            out.levels.push_back(reused); // its description comes with the kept images
            continue;
        }
        // Level 0 keeps every card at full detail: the sun images come from it.
        out.levels.push_back(plan_sun_map(s, shape, scene,
                                          LevelLimits{.allow_layered = k == 0,
                                                      .max_kernel_texels = CascadeOptions::kMaxKernelTexels,
                                                      .edge_texels = CascadeOptions::kBlendTexels + 2,
                                                      .thin_cards = k > 0,
                                                      .off_ground_slabs = k == 0,
                                                      .min_kernel_texels = 0.0,
                                                      .stable_extent = level.stable_extent}));
        LevelPlan& plan = out.levels.back();
        plan.wind_update = update;
        plan.wind_refresh = refresh;
        const double level_motion = s.wind.still() ? 0.0 : frame_motion;
        plan.keep = may_keep && plan.frame.active &&
                    (lagging || level_motion <= view.cascades.cache_motion_texels * plan.frame.ls.texel);
        if (plan.keep)
            out.kept[k] = s, out.kept_texel[k] = plan.frame.ls.texel, out.kept_frame[k] = out.frame;
        else
            out.kept[k].reset();       // computed anew and not kept: any copy is stale
        if (!plan.frame.sun.up) break; // fully eclipsed: one level says V = 0
    }
    const bool may_mark = settings.skip_unneeded && view.cascades.skip_unseen_tiles;
    for (LevelPlan& plan : out.levels) {
        plan.marked = may_mark && !plan.reused && !plan.keep && plan.frame.active && kernel_reads_view_marks(plan.run);
        out.mark_tiles = out.mark_tiles || plan.marked;
    }
    // No level: the sun is down (V = 0), or nothing the camera sees lies between the
    // casters' heights (V = 1, sun.up with no level).
    if (out.levels.empty())
        out.sun.up = sun.above_horizon() && !shape.fully_eclipsed();
    else
        out.sun.up = out.levels.front().reused || out.levels.front().frame.sun.up;
    out.sun.scale = out.sun.up ? float(shape.visible_fraction()) : 0.0f;
    plan_far_field(out, settings, view, shape, scene, sun.L);
    return out;
}

} // namespace kmr
