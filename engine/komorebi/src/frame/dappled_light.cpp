#include "frame/dappled_light.hpp"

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
    : ctx_(ctx), scene_(scene), uploads_(ctx, kFramesInFlight), sun_pass_(ctx), slab_raster_(ctx, scene),
      kernel_(ctx, shape), ground_pass_(ctx), far_pass_(ctx), view_pass_(ctx, shape.desc().radius_deg),
      view_tiles_(ctx), methods_(kernel_methods().size()) {}

DappledLight::~DappledLight() = default;

DappledFrame DappledLight::add_passes(graph::RenderGraph& graph, const DappledSettings& s) {
    const LevelPlan plan = plan_sun_map(s, kernel_.shape(), scene_.summary());
    return plan.frame.active ? declare_map(graph, plan) : plan.frame;
}

void DappledLight::add_pending_uploads(graph::RenderGraph& graph) {
    if (!uploads_.pending()) return;
    // Declared before the passes that read what it copies, and tied to none: the graph runs
    // a ready pass declared earlier first, so it leads the frame.
    graph.add_pass(
        "komorebi.uploads", PassKind::Transfer, [](PassBuilder& b) { b.side_effect(); },
        [this](PassContext& c) { uploads_.record(c.cmd()); });
}

DappledFrame DappledLight::declare_map(graph::RenderGraph& graph, const LevelPlan& plan, ImageHandle view_tiles) {
    DappledFrame frame = plan.frame;
    kernel_.prepare(frame.ls, uploads_);
    std::unique_ptr<SunKernelMethod>& method = methods_.at(size_t(plan.run));
    if (!method) method = create_kernel_method(plan.run, {ctx_, scene_, kernel_, uploads_});
    method->prepare(plan.settings);
    add_pending_uploads(graph);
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
        [this, ls, wind = plan.settings.wind, draws = plan.draws.runs](const SunData& d, PassContext& c) {
            sun_pass_.record(c.cmd(), scene_, draws, ls, wind, c.view(d.map), c.view(d.nearest));
        });
    frame.sun_map = sun_data.map;
    frame.nearest = sun_data.nearest;
    frame.view_tiles = view_tiles;

    KernelFrame k(graph, frame, plan.settings, plan.draws.runs, kernel_);
    const KernelOutputs out = method->add(k);
    frame.visibility = out.visibility;
    frame.tiles = out.tiles;
    frame.slab_maps = out.slab_maps;
    if (!out.slab_maps.empty()) frame.slab_plan = out.slab_plan; // else the plan's, for the slabs below
    frame.method_reason += out.reason;
    if (frame.off_ground.height_slabs && frame.slab_maps.empty()) {
        // sat, separable or brute on a view's level 0: the slabs the plan sized, for its
        // receivers off the ground.
        const SlabMaps maps = slab_raster_.add(graph, ls, plan.settings.wind, frame.slab_plan, plan.draws.runs);
        frame.slab_maps.assign(maps.begin(), maps.begin() + frame.slab_plan.count);
    }
    return frame;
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

DappledFrame DappledLight::declare_far_field(graph::RenderGraph& graph, const FarFieldPlan& plan, KeptLevels* store) {
    if (plan.reused) return store->import_far_field(graph);
    DappledFrame frame = plan.map.frame;
    const LightSpace ls = frame.ls;
    constexpr uint32_t reduce = FarFieldPlan::kReduce;
    const uint32_t w = (ls.width + reduce - 1) / reduce, h = (ls.height + reduce - 1) / reduce;
    struct MapData {
        ImageHandle transmittance;
    };
    const MapData& map = graph.add_pass<MapData>(
        "far_field", PassKind::Graphics,
        [&](PassBuilder& b, MapData& d) {
            d.transmittance = b.color_output(
                b.create_image("far_transmittance", {ls.width, ls.height, FarFieldPass::kTransmittanceFormat}));
        },
        [this, ls, draws = plan.map.draws.runs](const MapData& d, PassContext& c) {
            far_pass_.record_map(c.cmd(), scene_, draws, ls, c.view(d.transmittance));
        });
    const ImageHandle target = store ? store->write_far_field(graph, w, h, frame)
                                     : graph.create_image("far_field", {w, h, FarFieldPass::kFormat});
    struct MeanData {
        ImageHandle transmittance, far_field;
    };
    frame.visibility =
        graph
            .add_pass<MeanData>(
                "far_field.mean", PassKind::Compute,
                [&](PassBuilder& b, MeanData& d) {
                    d.transmittance = b.sample(map.transmittance, Shader::Compute);
                    d.far_field = b.write_storage(target);
                },
                [this, w, h](const MeanData& d, PassContext& c) {
                    far_pass_.record_mean(c.cmd(), c.view(d.transmittance), c.view(d.far_field), w, h, reduce);
                })
            .far_field;
    return frame;
}

ViewFrame DappledLight::declare_view(graph::RenderGraph& graph, const FramePlan& plan, const ViewRequest& view,
                                     VkExtent2D extent, uint64_t frame_index, KeptLevels* store) {
    ViewFrame out;
    out.plan = plan.cascades;
    out.levels_reused = plan.levels_reused();
    for (size_t k = 0; k < plan.levels.size(); ++k)
        out.levels.push_back(plan.levels[k].reused ? store->import_kept(graph, k) : plan.levels[k].frame);
    // What the shaders read of each level is fixed once its light space is: packed once for
    // the marks, the mask and a host's forward shaders (level 0's slabs once declared, below).
    out.shader_levels = ViewVisibilityPass::shader_levels(out.levels, out.plan, view.camera.position - scene_.origin());
    ViewTilesPass::Marks marks{};
    if (plan.mark_tiles) {
        std::array<bool, kMaxLevels> wanted{};
        for (size_t k = 0; k < plan.levels.size(); ++k)
            wanted[k] = plan.levels[k].marked;
        std::vector<LightSpace> spaces;
        for (const DappledFrame& level : out.levels)
            spaces.push_back(level.ls);
        marks = view_tiles_.add(graph, {view.depth, view.transform, scene_.origin(), frame_index}, spaces,
                                out.shader_levels, wanted);
    }
    for (size_t k = 0; k < plan.levels.size(); ++k) {
        const LevelPlan& level = plan.levels[k];
        DappledFrame& f = out.levels[k];
        const uint64_t texels = uint64_t(f.ls.width) * f.ls.height;
        const uint32_t refresh = level.wind_update == WindUpdate::StillCasters ? 0 : level.wind_refresh;
        if (level.reused) f.texels = {0, 0, false, texels, refresh};
        if (level.reused || !level.frame.active) continue;
        f = declare_map(graph, level, marks[k]);
        f.texels = {texels, texels, level.marked, 0, refresh};
        if (level.keep) store->keep(graph, k, f);
    }
    if (!out.levels.empty()) // level 0's slab maps exist now that its passes are declared
        out.shader_levels.front().slabs = ViewVisibilityPass::slab_constants(out.levels.front());
    out.sun = plan.sun;
    out.mask =
        graph.create_image("view_visibility_mask", {extent.width, extent.height, ViewVisibilityPass::kMaskFormat});
    if (view.write_positions)
        out.positions =
            graph.create_image("view_positions", {extent.width, extent.height, ViewVisibilityPass::kPositionFormat});
    if (plan.far.needed && out.sun.up) out.far = declare_far_field(graph, plan.far, store);
    out.far_level = ViewVisibilityPass::far_level(out.far);
    if (!out.sun.up) { // V = 0 where a surface is seen; the sky keeps V = 1 (no position, A = 0)
        out.levels.clear();
        out.shader_levels.clear();
    }
    const ViewVisibilityPass::Written written = view_pass_.add(
        graph, ViewVisibilityPass::inputs_of(out.levels, out.far), out.levels_buffer(), view.depth, view.transform,
        scene_.origin(), out.mask, out.positions, frame_index, out.sun.up ? -1.0f : 0.0f);
    out.mask = written.mask;
    out.positions = written.positions;
    out.tan_alpha = view_pass_.tan_alpha();
    return out;
}

} // namespace kmr
