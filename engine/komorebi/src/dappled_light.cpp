#include "komorebi/dappled_light.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace kmr {

using graph::BufferHandle;
using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Shader;

namespace {

/// printf into a std::string, for the method notes.
template <typename... Args>
std::string format(const char* fmt, Args... args) {
    char text[160];
    std::snprintf(text, sizeof text, fmt, args...);
    return text;
}

/// auto's sun map: kernels of a few texels blur leaf edges rasterized at the receivers'
/// density (the small tree's 6-texel kernels: RMSE 0.020, at 10 texels 0.013), so a small
/// crop gets a finer map, at most 2x and while it stays within kAutoRefinedMapMax.
/// Kernels under kAutoRefineFrom are left alone: the hard shadow is exact enough there.
constexpr double kAutoMinKernelTexels = 10.0, kAutoRefineFrom = 2.0;
constexpr uint32_t kAutoRefinedMapMax = 1024;

/// The factor (<= 1) to scale the ground texel by, 1 for no refinement.
double auto_texel_scale(const LightSpace& ls) {
    const double r = ls.max_kernel_radius_texels;
    if (r < kAutoRefineFrom || r >= kAutoMinKernelTexels || ls.capped || ls.kernel_capped) return 1.0;
    const double side = double(std::max(ls.width, ls.height));
    return std::min(1.0, std::max({r / kAutoMinKernelTexels, 0.5, side / kAutoRefinedMapMax}));
}

} // namespace

DappledLight::DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape)
    : ctx_(ctx), scene_(scene), sun_pass_(ctx), kernel_(ctx, shape), ground_pass_(ctx) {}

DappledFrame DappledLight::add_passes(graph::RenderGraph& graph, const DappledSettings& s) {
    DappledFrame frame;
    const sun::SunFrame sun = sun::make_sun_frame(s.sun_elevation_deg, s.sun_azimuth_deg);
    const sun::Shape& shape = kernel_.shape();
    if (!sun.above_horizon() || shape.fully_eclipsed()) { // V = 0, nothing to run
        frame.skipped = sun.above_horizon() ? "the sun is fully eclipsed" : "the sun is at or below the horizon";
        return frame;
    }
    frame.sun_up = true;
    frame.sun_scale = static_cast<float>(shape.visible_fraction());

    LightSpaceRequest request;
    request.sun = sun;
    request.sun_radius_deg = shape.desc().radius_deg;
    request.receivers = s.receivers;
    request.ground_texel = s.ground_texel;
    request.casters = scene_.caster_bounds();
    request.local_origin = scene_.origin();
    request.max_map_size = s.max_sun_map_size;
    request.forced_map_size = s.sun_map_size;
    request.max_kernel_radius = SunKernelPass::kMaxRadius - 1; // the fractional blend reads r0 + 1
    frame.ls = fit_light_space(request);
    const double texel_scale = s.method == KernelMethod::Auto && s.sun_map_size == 0 ? auto_texel_scale(frame.ls) : 1.0;
    if (texel_scale < 1.0) {
        request.ground_texel *= texel_scale;
        frame.ls = fit_light_space(request);
    }
    std::vector<uint32_t> draws = SunMapPass::visible_casters(scene_, frame.ls);
    if (!s.skip_unneeded) { // every casting mesh, culled or not
        draws.clear();
        for (uint32_t i = 0; i < scene_.draws().size(); ++i)
            if (scene_.draws()[i].casts) draws.push_back(i);
    }
    frame.casters_drawn = static_cast<uint32_t>(draws.size());
    for (const GpuDraw& d : scene_.draws()) frame.casters_culled += d.casts ? 1 : 0;
    frame.casters_culled -= frame.casters_drawn;
    if (draws.empty() && s.skip_unneeded) { // nothing can shadow the receivers: V = 1, nothing to run
        frame.uniform_visibility = 1.0f;
        frame.skipped = "no caster between the sun and the receivers";
        return frame;
    }
    frame.active = true;
    kernel_.prepare(frame.ls);
    frame.method = kernel_.resolve(s.method, &frame.method_reason);
    if (s.method == KernelMethod::Auto && frame.method == KernelMethod::Sat &&
        casters_need_layers(scene_.caster_bounds(), frame.ls, shape.desc().radius_deg, &frame.method_reason))
        frame.method = KernelMethod::Layered;
    if (texel_scale < 1.0)
        frame.method_reason += format("; sun map %.2fx finer for kernels of %.0f texels", 1.0 / texel_scale,
                                      kAutoMinKernelTexels);

    const LightSpace ls = frame.ls;
    const uint32_t w = ls.width, h = ls.height;
    const WindGpu wind = s.wind;
    // Layered draws its own slabs; the other methods share the one sun pass.
    const bool hard = s.skip_unneeded && ls.max_kernel_radius_texels < 0.5 && frame.method != KernelMethod::Layered;

    struct SunData { ImageHandle map, nearest; };
    const SunData& sun_data = graph.add_pass<SunData>(
        "sun", PassKind::Graphics,
        [&](PassBuilder& b, SunData& d) {
            d.map = b.color_output(b.create_image("sun_map", {w, h, SunMapPass::kSumsFormat}));
            d.nearest = b.color_output(b.create_image("sun_nearest", {w, h, SunMapPass::kNearestFormat}));
        },
        [this, ls, wind, draws](const SunData& d, PassContext& c) {
            sun_pass_.record(c.cmd(), scene_, draws, ls, wind, c.view(d.map), c.view(d.nearest));
        });
    frame.sun_map = sun_data.map;
    frame.nearest = sun_data.nearest;

    if (hard) { // every kernel under half a texel: the hard shadow is exact enough
        frame.skipped = "every kernel is under half a texel: hard visibility, no convolution";
        struct HardData { ImageHandle map, visibility; };
        frame.visibility = graph
                               .add_pass<HardData>(
                                   "kernel.hard", PassKind::Compute,
                                   [&](PassBuilder& b, HardData& d) {
                                       d.map = frame.sun_map;
                                       b.read_storage(d.map);
                                       d.visibility = b.write_storage(
                                           b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
                                   },
                                   [this, ls](const HardData& d, PassContext& c) {
                                       kernel_.record_hard(c.cmd(), ls, c.view(d.map), c.view(d.visibility));
                                   })
                               .visibility;
        return frame;
    }

    const SatBuild sat = add_sat_build(graph, ls, frame.sun_map, "kernel.sat_rows", "kernel.sat_columns", "sat", "");

    const KernelMethod method = frame.method;
    if (method == KernelMethod::Separable) {
        frame.visibility = add_separable(graph, frame, sat.sat, sat.row_sums, s);
        return frame;
    }
    if (method == KernelMethod::Layered) {
        frame.visibility = add_layered(graph, frame, s); // the SAT above is culled: unused
        return frame;
    }

    if (s.skip_unneeded) { // tiles whose footprint is all open or all opaque skip the kernel
        struct TilesData { ImageHandle sat, tiles; };
        const VkExtent2D grid = SunKernelPass::tile_grid(ls);
        frame.tiles = graph
                          .add_pass<TilesData>(
                              "kernel.tiles", PassKind::Compute,
                              [&](PassBuilder& b, TilesData& d) {
                                  d.sat = sat.sat;
                                  b.read_storage(d.sat);
                                  d.tiles = b.write_storage(b.create_image(
                                      "tiles", {grid.width, grid.height, SunKernelPass::kTileFormat}));
                              },
                              [this, ls](const TilesData& d, PassContext& c) {
                                  kernel_.record_tiles(c.cmd(), ls, c.view(d.sat), c.view(d.tiles));
                              })
                          .tiles;
    }
    struct KernelData { ImageHandle sat, map, tiles, visibility; BufferHandle row_t, sat_t; };
    const KernelData& kernel = graph.add_pass<KernelData>(
        std::string("kernel.") + kernel_method_name(method), PassKind::Compute,
        [&](PassBuilder& b, KernelData& d) {
            d.sat = sat.sat;
            d.tiles = frame.tiles;
            b.read_storage(d.sat);
            if (method == KernelMethod::Brute) {
                d.map = frame.sun_map;
                b.read_storage(d.map);
            } else {
                d.row_t = sat.row_t;
                d.sat_t = sat.sat_t;
                b.read_storage(d.row_t);
                b.read_storage(d.sat_t);
            }
            if (d.tiles.valid()) b.read_storage(d.tiles);
            d.visibility = b.write_storage(b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
        },
        [this, ls, method](const KernelData& d, PassContext& c) {
            const VkImageView tiles = d.tiles.valid() ? c.view(d.tiles) : VK_NULL_HANDLE;
            if (method == KernelMethod::Brute)
                kernel_.record_brute(c.cmd(), ls, c.view(d.sat), c.view(d.map), tiles, c.view(d.visibility));
            else
                kernel_.record_sat(c.cmd(), ls, {c.view(d.sat), c.buffer(d.row_t), c.buffer(d.sat_t)}, tiles,
                                   c.view(d.visibility));
        });
    frame.visibility = kernel.visibility;
    return frame;
}

DappledLight::SatBuild DappledLight::add_sat_build(graph::RenderGraph& graph, const LightSpace& ls,
                                                  ImageHandle sun_map, const std::string& rows_pass,
                                                  const std::string& columns_pass, const std::string& resource,
                                                  const std::string& tag) {
    const uint32_t w = ls.width, h = ls.height;
    struct SumsData { ImageHandle in, out; BufferHandle t; }; // t: T alone, packed
    const SumsData& rows = graph.add_pass<SumsData>(
        rows_pass, PassKind::Compute,
        [&](PassBuilder& b, SumsData& d) {
            d.in = sun_map;
            b.read_storage(d.in);
            d.out = b.write_storage(b.create_image(resource + "_rows" + tag, {w, h, SunKernelPass::kSatFormat}));
            d.t = b.write_storage(b.create_buffer(resource + "_row_t" + tag, {SunKernelPass::row_t_bytes(ls)}));
        },
        [this, ls](const SumsData& d, PassContext& c) {
            kernel_.record_row_sums(c.cmd(), ls, c.view(d.in), c.view(d.out), c.buffer(d.t));
        });
    const SumsData& table = graph.add_pass<SumsData>(
        columns_pass, PassKind::Compute,
        [&](PassBuilder& b, SumsData& d) {
            d.in = rows.out;
            b.read_storage(d.in);
            // Transposed: height x width (sat_layout.glsl).
            d.out = b.write_storage(b.create_image(resource + tag, {h, w, SunKernelPass::kSatFormat}));
            d.t = b.write_storage(b.create_buffer(resource + "_t" + tag, {SunKernelPass::row_t_bytes(ls)}));
        },
        [this, ls](const SumsData& d, PassContext& c) {
            kernel_.record_columns(c.cmd(), ls, c.view(d.in), c.view(d.out), c.buffer(d.t));
        });
    return {rows.out, table.out, rows.t, table.t};
}

ImageHandle DappledLight::add_separable(graph::RenderGraph& graph, DappledFrame& frame, ImageHandle sat,
                                        ImageHandle row_sums, const DappledSettings& s) {
    if (!separable_ || separable_->options().rank != s.separable.rank ||
        separable_->options().error_budget != s.separable.error_budget)
        separable_ = std::make_unique<SeparableKernelPass>(ctx_, kernel_.shape(), s.separable);
    const sun::SeparableKernel& k = separable_->kernel();
    double peak = 0.0;
    for (int row = 0; row < k.n; ++row)
        for (int col = 0; col < k.n; ++col) peak = std::max(peak, k.at(row, col));
    frame.method_reason += format("; rank %d: kernel error %.3f, negative lobe %.0f %% of the peak", k.rank,
                                  k.relative_error, peak > 0 ? 100.0 * k.min_value / peak : 0.0);

    const LightSpace ls = frame.ls;
    const uint32_t w = ls.width, h = ls.height;
    const float max_radius = float(std::max(kernel_.table_radius(), 1));
    const int images = separable_->row_images();
    const SeparableKernelPass* pass = separable_.get();

    struct HorizontalData { ImageHandle sat, row_sums, map, lo, hi; };
    const HorizontalData& rows = graph.add_pass<HorizontalData>(
        "kernel.separable_h", PassKind::Compute,
        [&](PassBuilder& b, HorizontalData& d) {
            d.sat = sat;
            d.row_sums = row_sums;
            d.map = frame.sun_map;
            b.read_storage(d.sat);
            b.read_storage(d.row_sums);
            b.read_storage(d.map);
            d.lo = b.write_storage(b.create_image("separable_rows_lo", {w, h, SeparableKernelPass::kRowsFormat}));
            if (images > 1)
                d.hi = b.write_storage(b.create_image("separable_rows_hi", {w, h, SeparableKernelPass::kRowsFormat}));
        },
        [pass, ls, max_radius, images](const HorizontalData& d, PassContext& c) {
            pass->record_horizontal(c.cmd(), ls, max_radius, c.view(d.sat), c.view(d.row_sums), c.view(d.map),
                                    c.view(d.lo), c.view(images > 1 ? d.hi : d.lo));
        });

    struct ColumnsData { ImageHandle sat, map, lo, hi, visibility; };
    return graph
        .add_pass<ColumnsData>(
            "kernel.separable_v", PassKind::Compute,
            [&](PassBuilder& b, ColumnsData& d) {
                d.sat = sat;
                d.map = frame.sun_map;
                d.lo = rows.lo;
                d.hi = rows.hi;
                b.read_storage(d.sat);
                b.read_storage(d.map);
                b.read_storage(d.lo);
                if (images > 1) b.read_storage(d.hi);
                d.visibility = b.write_storage(b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
            },
            [pass, ls, max_radius, images](const ColumnsData& d, PassContext& c) {
                pass->record_vertical(c.cmd(), ls, max_radius, c.view(d.sat), c.view(d.map), c.view(d.lo),
                                      c.view(images > 1 ? d.hi : d.lo), c.view(d.visibility));
            })
        .visibility;
}

ImageHandle DappledLight::add_layered(graph::RenderGraph& graph, DappledFrame& frame, const DappledSettings& s) {
    if (!layered_) layered_ = std::make_unique<LayeredKernelPass>(ctx_, kernel_.shape());
    const SlabPlan plan = plan_slabs(scene_.caster_bounds(), s.layers);
    layered_->prepare(plan);
    frame.method_reason += format("; %d height slabs of %.2f m from %.2f m", plan.count,
                                  plan.per_metre > 0 ? 1.0 / plan.per_metre : 0.0, double(plan.lowest));

    const LightSpace ls = frame.ls;
    const uint32_t w = ls.width, h = ls.height;
    const WindGpu wind = s.wind;
    const int K = plan.count;
    const LayeredKernelPass* pass = layered_.get();
    using Views = std::array<VkImageView, LayeredKernelPass::kMaxSlabs>;

    struct SlabsData { std::array<ImageHandle, LayeredKernelPass::kMaxSlabs> maps; };
    const SlabsData& slabs = graph.add_pass<SlabsData>(
        "sun.layers", PassKind::Graphics,
        [&](PassBuilder& b, SlabsData& d) {
            for (int k = 0; k < K; ++k)
                d.maps[k] = b.color_output(
                    b.create_image("sun_slab." + std::to_string(k), {w, h, LayeredKernelPass::kSlabFormat}));
        },
        [this, pass, ls, wind, plan](const SlabsData& d, PassContext& c) {
            Views views{};
            for (int k = 0; k < plan.count; ++k) views[k] = c.view(d.maps[k]);
            pass->record_slabs(c.cmd(), scene_, ls, wind, plan, views);
        });

    // Slab by slab, the sat method exactly as the single-layer frame runs it.
    struct SpansData { ImageHandle sat, visibility; BufferHandle row_t, sat_t; };
    std::array<ImageHandle, LayeredKernelPass::kMaxSlabs> slab_v, slab_sat;
    for (int k = 0; k < K; ++k) {
        const std::string tag = "." + std::to_string(k);
        const SatBuild slab = add_sat_build(graph, ls, slabs.maps[k], "kernel.layered_rows" + tag,
                                             "kernel.layered_columns" + tag, "slab_sat", tag);
        slab_sat[k] = slab.sat;
        slab_v[k] = graph
                        .add_pass<SpansData>(
                            "kernel.layered_spans" + tag, PassKind::Compute,
                            [&](PassBuilder& b, SpansData& d) {
                                d.sat = slab.sat;
                                d.row_t = slab.row_t;
                                d.sat_t = slab.sat_t;
                                b.read_storage(d.sat);
                                b.read_storage(d.row_t);
                                b.read_storage(d.sat_t);
                                d.visibility = b.write_storage(
                                    b.create_image("slab_visibility" + tag, {w, h, SunKernelPass::kVisibilityFormat}));
                            },
                            [this, ls](const SpansData& d, PassContext& c) {
                                kernel_.record_sat(c.cmd(), ls, {c.view(d.sat), c.buffer(d.row_t), c.buffer(d.sat_t)},
                                                   c.view(d.visibility));
                            })
                        .visibility;
    }

    if (s.joint.enabled && K > 1) {
        LayeredKernelPass::JointInputs in;
        in.count = K;
        in.samples_per_axis = joint_samples_per_axis(s.joint);
        in.table_radius = kernel_.table_radius();
        frame.method_reason += format("; joint integral (%d x %d points) where 2+ slabs are partial",
                                      in.samples_per_axis, in.samples_per_axis);
        struct JointData { std::array<ImageHandle, LayeredKernelPass::kMaxSlabs> sats, maps, slabs; ImageHandle visibility; };
        return graph
            .add_pass<JointData>(
                "kernel.layered_joint", PassKind::Compute,
                [&](PassBuilder& b, JointData& d) {
                    for (int k = 0; k < K; ++k) {
                        d.sats[k] = slab_sat[k];
                        d.maps[k] = slabs.maps[k];
                        d.slabs[k] = slab_v[k];
                        b.read_storage(d.sats[k]);
                        b.read_storage(d.maps[k]);
                        b.read_storage(d.slabs[k]);
                    }
                    d.visibility = b.write_storage(b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
                },
                [pass, ls, in](const JointData& d, PassContext& c) {
                    LayeredKernelPass::JointInputs views = in;
                    for (int k = 0; k < in.count; ++k) {
                        views.sats[k] = c.view(d.sats[k]);
                        views.maps[k] = c.view(d.maps[k]);
                        views.visibility[k] = c.view(d.slabs[k]);
                    }
                    pass->record_joint(c.cmd(), ls, views, c.view(d.visibility));
                })
            .visibility;
    }

    struct CombineData { std::array<ImageHandle, LayeredKernelPass::kMaxSlabs> slabs; ImageHandle visibility; };
    return graph
        .add_pass<CombineData>(
            "kernel.layered_combine", PassKind::Compute,
            [&](PassBuilder& b, CombineData& d) {
                for (int k = 0; k < K; ++k) {
                    d.slabs[k] = slab_v[k];
                    b.read_storage(d.slabs[k]);
                }
                d.visibility = b.write_storage(b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
            },
            [pass, ls, K](const CombineData& d, PassContext& c) {
                Views views{};
                for (int k = 0; k < K; ++k) views[k] = c.view(d.slabs[k]);
                pass->record_combine(c.cmd(), ls, K, views, c.view(d.visibility));
            })
        .visibility;
}

graph::ImageHandle DappledLight::add_ground_map(graph::RenderGraph& graph, DappledFrame& frame,
                                                const GroundRect& rect, graph::ImageHandle ground) {
    struct GroundData { ImageHandle visibility, ground; };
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
                d.visibility = frame.visibility;
                b.sample(d.visibility, Shader::Compute);
                d.ground = b.write_storage(ground);
            },
            [this, ls = frame.ls, rect](const GroundData& d, PassContext& c) {
                const VkExtent2D e = c.extent(d.ground);
                ground_pass_.record(c.cmd(), ls, rect, c.view(d.visibility), c.view(d.ground), e.width, e.height);
            })
        .ground;
}

} // namespace kmr
