#include "frame/dappled_light.hpp"

#include "plan/choose_method.hpp"
#include "module/level_reuse.hpp"
#include "methods/method.hpp"

#include <array>
#include <optional>

namespace kmr {

using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Shader;

DappledLight::DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape)
    : ctx_(ctx), scene_(scene), sun_pass_(ctx), kernel_(ctx, shape), ground_pass_(ctx),
      view_pass_(ctx, shape.desc().radius_deg), view_tiles_(ctx), methods_(kernel_methods().size()) {}

DappledLight::~DappledLight() = default;

DappledFrame DappledLight::add_passes(graph::RenderGraph& graph, const DappledSettings& s) {
    LevelPlan plan = plan_level(s, LevelLimits{});
    if (plan.frame.active) declare_level(graph, s, plan, {});
    return plan.frame;
}

DappledLight::LevelPlan DappledLight::plan_level(const DappledSettings& s, const LevelLimits& limits) const {
    LevelPlan plan;
    DappledFrame& frame = plan.frame;
    const sun::SunFrame sun = sun::make_sun_frame(s.sun_elevation_deg, s.sun_azimuth_deg);
    const sun::Shape& shape = kernel_.shape();
    if (!sun.above_horizon() || shape.fully_eclipsed()) { // V = 0, nothing to run
        frame.skipped = sun.above_horizon() ? "the sun is fully eclipsed" : "the sun is at or below the horizon";
        return plan;
    }
    frame.sun_up = true;
    frame.sun_scale = static_cast<float>(shape.visible_fraction());

    MethodQuery query;
    query.requested = s.method;
    query.allow_layered = limits.allow_layered;
    LightSpaceRequest& request = query.light;
    request.sun = sun;
    request.sun_radius_deg = shape.desc().radius_deg;
    request.receivers = s.receivers;
    request.ground_texel = s.ground_texel;
    request.casters = scene_.caster_bounds();
    request.local_origin = scene_.origin();
    request.max_map_size = s.max_sun_map_size;
    request.forced_map_size = s.sun_map_size;
    request.max_kernel_radius = limits.max_kernel_texels;
    request.edge_texels = limits.edge_texels;
    const MethodChoice choice = choose_method(query);
    frame.ls = choice.ls;

    plan.draws = SunMapPass::visible_casters(scene_, frame.ls);
    if (!s.skip_unneeded) { // every casting mesh, culled or not
        plan.draws.clear();
        for (uint32_t i = 0; i < scene_.draws().size(); ++i)
            if (scene_.draws()[i].casts) plan.draws.push_back(i);
    }
    frame.casters_drawn = static_cast<uint32_t>(plan.draws.size());
    for (const GpuDraw& d : scene_.draws())
        frame.casters_culled += d.casts ? 1 : 0;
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

void DappledLight::declare_level(graph::RenderGraph& graph, const DappledSettings& s, LevelPlan& plan,
                                 ImageHandle view_tiles) {
    DappledFrame& frame = plan.frame;
    kernel_.prepare(frame.ls);
    const LightSpace ls = frame.ls;
    const uint32_t w = ls.width, h = ls.height;
    struct SunData {
        ImageHandle map, nearest;
    };
    const SunData& sun_data = graph.add_pass<SunData>(
        "sun", PassKind::Graphics,
        [&](PassBuilder& b, SunData& d) {
            d.map = b.color_output(b.create_image("sun_map", {w, h, SunMapPass::kSumsFormat}));
            d.nearest = b.color_output(b.create_image("sun_nearest", {w, h, SunMapPass::kNearestFormat}));
        },
        [this, ls, wind = s.wind, draws = plan.draws](const SunData& d, PassContext& c) {
            sun_pass_.record(c.cmd(), scene_, draws, ls, wind, c.view(d.map), c.view(d.nearest));
        });
    frame.sun_map = sun_data.map;
    frame.nearest = sun_data.nearest;
    frame.view_tiles = view_tiles;

    std::unique_ptr<SunKernelMethod>& method = methods_.at(size_t(plan.run));
    if (!method) method = create_kernel_method(plan.run, {ctx_, scene_, kernel_});
    KernelFrame k(graph, frame, s, plan.draws, kernel_);
    frame.visibility = method->add(k);
}

graph::ImageHandle DappledLight::add_ground_map(graph::RenderGraph& graph, DappledFrame& frame, const GroundRect& rect,
                                                graph::ImageHandle ground) {
    struct GroundData {
        ImageHandle visibility, ground;
    };
    if (!frame.active) {
        // A skipped frame (sun down: V = 0; no caster: V = 1): a clear, no kernel work.
        return graph
            .add_pass<GroundData>(
                "ground_map", PassKind::Transfer,
                [&](PassBuilder& b, GroundData& d) { d.ground = b.transfer_dst(ground); },
                [v = frame.uniform_visibility](const GroundData& d, PassContext& c) {
                    VkClearColorValue zero{{v, v, v, v}};
                    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                    vkCmdClearColorImage(c.cmd(), c.image(d.ground), c.layout(d.ground), &zero, 1, &range);
                })
            .ground;
    }
    return graph
        .add_pass<GroundData>(
            "ground_map", PassKind::Compute,
            [&](PassBuilder& b, GroundData& d) {
                d.visibility = b.sample(frame.visibility, Shader::Compute);
                d.ground = b.write_storage(ground);
            },
            [this, ls = frame.ls, rect](const GroundData& d, PassContext& c) {
                const VkExtent2D e = c.extent(d.ground);
                ground_pass_.record(c.cmd(), ls, rect, c.view(d.visibility), c.view(d.ground), e.width, e.height);
            })
        .ground;
}

ViewFrame DappledLight::add_view(graph::RenderGraph& graph, const DappledSettings& settings, const ViewRequest& view,
                                 VkExtent2D extent, uint64_t frame_index, LevelReuse* reuse) {
    ViewFrame out;
    const sun::SunFrame sun = sun::make_sun_frame(settings.sun_elevation_deg, settings.sun_azimuth_deg);
    out.sun_direction = sun.L;
    if (sun.above_horizon()) {
        const double aspect = double(extent.width) / double(extent.height);
        const scene::Bounds& casters = scene_.caster_bounds();
        CascadeScene shading{sun.L, 0.0, 0.0};
        if (!casters.empty()) shading.bottom = std::min(0.0, double(casters.min.y)), shading.top = casters.max.y;
        out.plan = plan_cascades(view.camera, aspect, extent.height, settings.ground_texel, shading, view.cascades);
    }
    // A level kept for later frames needs V over its whole map (a later view may read any
    // of it); any other level computes the tiles this view's pixels read only.
    const bool keep_for_later =
        reuse && view.cascades.keep_still_levels && settings.skip_unneeded && settings.wind.dir_strength.z == 0.0f;
    // Every level's light space first: the marks of the tiles the view reads weigh the
    // levels against each other, and the kernels that skip the rest come after them.
    std::vector<DappledSettings> level_settings;
    std::vector<std::optional<LevelPlan>> plans; // empty where a kept level stands in
    for (const CascadeLevel& level : out.plan) {
        DappledSettings s = settings;
        s.receivers = level.receivers;
        s.ground_texel = level.ground_texel;
        s.sun_map_size = 0; // each level's texel comes from its footprint
        const size_t k = out.levels.size();
        level_settings.push_back(s);
        if (std::optional<DappledFrame> kept = reuse ? reuse->reuse(graph, k, s) : std::nullopt) {
            out.levels.push_back(*kept);
            plans.emplace_back();
            ++out.levels_reused;
            continue;
        }
        plans.push_back(
            plan_level(s, LevelLimits{k == 0, CascadeOptions::kMaxKernelTexels, CascadeOptions::kBlendTexels + 2}));
        out.levels.push_back(plans.back()->frame);
        if (!out.levels.back().sun_up) break; // fully eclipsed: one level says V = 0
    }
    // What the shaders read of each level is fixed once its light space is: packed once for
    // the marks, the mask and a host's forward shaders (level 0's slabs once declared, below).
    out.shader_levels = ViewVisibilityPass::shader_levels(out.levels);
    ViewTilesPass::Marks marks{};
    if (!keep_for_later && settings.skip_unneeded && view.cascades.skip_unseen_tiles) {
        std::array<bool, CascadeOptions::kMaxLevels> wanted{};
        for (size_t k = 0; k < plans.size(); ++k)
            wanted[k] = plans[k] && plans[k]->frame.active && ViewTilesPass::kernel_reads_marks(plans[k]->run);
        marks = view_tiles_.add(graph, {view.depth, view.transform, scene_.origin(), frame_index}, out.levels,
                                out.shader_levels, wanted);
    }
    for (size_t k = 0; k < plans.size(); ++k) {
        if (!plans[k]) continue;
        if (plans[k]->frame.active) declare_level(graph, level_settings[k], *plans[k], marks[k]);
        out.levels[k] = plans[k]->frame;
        if (keep_for_later)
            reuse->keep(graph, k, level_settings[k], out.levels[k]);
        else if (reuse)
            reuse->forget(k); // computed anew: any copy it had is stale
    }
    if (!out.levels.empty()) // level 0's slab maps exist now that its passes are declared
        out.shader_levels.front().slabs = ViewVisibilityPass::slab_constants(out.levels.front());
    // No level: the sun is down (V = 0), or nothing the camera sees lies between the
    // casters' heights (V = 1, sun_up with no level).
    out.sun_up = out.levels.empty() ? sun.above_horizon() && !shape().fully_eclipsed() : out.levels.front().sun_up;
    out.sun_scale = out.sun_up ? float(shape().visible_fraction()) : 0.0f;
    out.mask =
        graph.create_image("view_visibility_mask", {extent.width, extent.height, ViewVisibilityPass::kMaskFormat});
    if (view.write_positions)
        out.positions =
            graph.create_image("view_positions", {extent.width, extent.height, ViewVisibilityPass::kPositionFormat});
    if (!out.sun_up) { // V = 0 where a surface is seen; the sky keeps V = 1 (no position, A = 0)
        out.levels.clear();
        out.shader_levels.clear();
    }
    const ViewVisibilityPass::Written written =
        view_pass_.add(graph, out.levels, out.shader_levels, view.depth, view.transform, scene_.origin(), out.mask,
                       out.positions, frame_index, out.sun_up ? -1.0f : 0.0f);
    out.mask = written.mask;
    out.positions = written.positions;
    out.tan_alpha = view_pass_.tan_alpha();
    return out;
}

} // namespace kmr
