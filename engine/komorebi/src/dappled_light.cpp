#include "komorebi/dappled_light.hpp"

namespace kmr {

using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Shader;

DappledLight::DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape)
    : ctx_(ctx), scene_(scene), sun_pass_(ctx), kernel_(ctx, shape), ground_pass_(ctx) {}

DappledFrame DappledLight::add_passes(graph::RenderGraph& graph, const DappledSettings& s) {
    DappledFrame frame;
    const sun::SunFrame sun = sun::make_sun_frame(s.sun_elevation_deg, s.sun_azimuth_deg);
    const sun::Shape& shape = kernel_.shape();
    if (!sun.above_horizon() || shape.fully_eclipsed()) return frame; // V = 0, nothing to run

    LightSpaceRequest request;
    request.sun = sun;
    request.sun_radius_deg = shape.desc().radius_deg;
    request.receivers = s.receivers;
    request.ground_texel = s.ground_texel;
    request.casters = scene_.caster_bounds();
    request.local_origin = scene_.origin();
    request.max_map_size = s.max_sun_map_size;
    request.forced_map_size = s.sun_map_size;
    frame.ls = fit_light_space(request);
    frame.active = true;
    frame.sun_scale = static_cast<float>(shape.visible_fraction());
    kernel_.prepare(frame.ls);
    frame.method = kernel_.resolve(s.method, &frame.method_reason);

    const LightSpace ls = frame.ls;
    const uint32_t w = ls.width, h = ls.height;
    const WindGpu wind = s.wind;

    struct SunData { ImageHandle map, nearest; };
    const SunData& sun_data = graph.add_pass<SunData>(
        "sun", PassKind::Graphics,
        [&](PassBuilder& b, SunData& d) {
            d.map = b.color_output(b.create_image("sun_map", {w, h, SunMapPass::kSumsFormat}));
            d.nearest = b.color_output(b.create_image("sun_nearest", {w, h, SunMapPass::kNearestFormat}));
        },
        [this, ls, wind](const SunData& d, PassContext& c) {
            sun_pass_.record(c.cmd(), scene_, ls, wind, c.view(d.map), c.view(d.nearest));
        });
    frame.sun_map = sun_data.map;
    frame.nearest = sun_data.nearest;

    struct StepData { ImageHandle in, out; };
    const StepData& rows = graph.add_pass<StepData>(
        "kernel.sat_rows", PassKind::Compute,
        [&](PassBuilder& b, StepData& d) {
            d.in = frame.sun_map;
            b.read_storage(d.in);
            d.out = b.write_storage(b.create_image("sat_rows", {w, h, SunKernelPass::kSatFormat}));
        },
        [this, ls](const StepData& d, PassContext& c) {
            kernel_.record_row_sums(c.cmd(), ls, c.view(d.in), c.view(d.out));
        });
    const StepData& sat = graph.add_pass<StepData>(
        "kernel.sat_columns", PassKind::Compute,
        [&](PassBuilder& b, StepData& d) {
            d.in = rows.out;
            b.read_storage(d.in);
            d.out = b.write_storage(b.create_image("sat", {w, h, SunKernelPass::kSatFormat}));
        },
        [this, ls](const StepData& d, PassContext& c) {
            kernel_.record_columns(c.cmd(), ls, c.view(d.in), c.view(d.out));
        });

    struct KernelData { ImageHandle sat, second, visibility; };
    const KernelMethod method = frame.method;
    const KernelData& kernel = graph.add_pass<KernelData>(
        std::string("kernel.") + kernel_method_name(method), PassKind::Compute,
        [&](PassBuilder& b, KernelData& d) {
            d.sat = sat.out;
            d.second = method == KernelMethod::Brute ? frame.sun_map : rows.out;
            b.read_storage(d.sat);
            b.read_storage(d.second);
            d.visibility = b.write_storage(b.create_image("visibility", {w, h, SunKernelPass::kVisibilityFormat}));
        },
        [this, ls, method](const KernelData& d, PassContext& c) {
            if (method == KernelMethod::Brute)
                kernel_.record_brute(c.cmd(), ls, c.view(d.sat), c.view(d.second), c.view(d.visibility));
            else
                kernel_.record_sat(c.cmd(), ls, c.view(d.sat), c.view(d.second), c.view(d.visibility));
        });
    frame.visibility = kernel.visibility;
    return frame;
}

graph::ImageHandle DappledLight::add_ground_map(graph::RenderGraph& graph, const DappledFrame& frame,
                                                const GroundRect& rect, graph::ImageHandle ground) {
    struct GroundData { ImageHandle visibility, ground; };
    if (!frame.active) {
        // Sun below the horizon or fully eclipsed: V = 0 everywhere, no kernel work.
        return graph
            .add_pass<GroundData>(
                "ground_map", PassKind::Transfer,
                [&](PassBuilder& b, GroundData& d) { d.ground = b.transfer_dst(ground); },
                [](const GroundData& d, PassContext& c) {
                    VkClearColorValue zero{};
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
