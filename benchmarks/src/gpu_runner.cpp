#include "gpu_runner.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_loop.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace kmr::bench {

namespace {

const graph::ResourceState kReadyToCopy{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
const vk::ImageState kCopySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE};

} // namespace

struct GpuRunner::Impl {
    const vk::Context& ctx;
    const Stage& stage;
    DappledSettings settings;
    uint32_t ground_px;
    GpuScene gpu_scene;
    DappledLight dappled;
    vk::Image ground;
    FrameLoop loop;
    double last_wall_ms = 0;
    double baseline_wall_ms = 0;

    Impl(const vk::Context& c, const Stage& st, const Setting& setting, uint32_t px)
        : ctx(c), stage(st), ground_px(px), gpu_scene(c, st.scene, st.origin),
          dappled(c, gpu_scene, sun::Shape::create(st.shape)),
          ground(c, {px, px, GroundMapPass::kFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1,
                     "bench.ground"}),
          loop(c) {
        settings.sun_elevation_deg = setting.elevation_deg;
        settings.sun_azimuth_deg = setting.azimuth_deg;
        settings.receivers = st.receivers;
        settings.sun_map_size = setting.map_size;
        settings.max_sun_map_size = std::max<uint32_t>(setting.map_size, 4096);
        // The sweep times the kernels themselves: the uniform-tile skip would let brute and
        // sat skip most of an opaque plate and compare the skip, not the methods. The skip
        // rules have their own rows (--only skip).
        settings.skip_unneeded = false;
    }

    ~Impl() { vkDeviceWaitIdle(ctx.device()); }

    /// Declares, records, submits and waits for one frame; returns its pass times.
    std::map<std::string, double> frame(const MethodVariant& method, Measurement& m) {
        DappledSettings s = settings;
        method.apply(s);
        const FrameLoop::Frame& f = loop.run([&](graph::RenderGraph& g) {
            DappledFrame frame = dappled.add_passes(g, s);
            if (method.family == "none") {
                // The baseline: no kernel pass at all; the ground map samples the sun map itself.
                frame.visibility = frame.sun_map;
                m.resolved = "none";
            } else {
                m.resolved = kernel_method_name(frame.method);
            }
            m.ls = frame.ls;
            graph::ImportedImage imp;
            imp.image = ground.handle();
            imp.view = ground.view();
            imp.desc = {ground_px, ground_px, GroundMapPass::kFormat, 1, ground.desc().usage};
            imp.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
            imp.final = kReadyToCopy;
            g.mark_output(dappled.add_ground_map(g, frame, stage.error_rect, g.import_image("ground", imp)));
        });
        last_wall_ms = f.submit_ms;

        std::map<std::string, double> times;
        if (f.passes.empty()) throw RuntimeError("komorebi-bench: the finished frame's timestamps are missing");
        for (const graph::PassTiming& p : f.passes)
            times[p.name] += p.gpu_ms;
        return times;
    }
};

GpuRunner::GpuRunner(const vk::Context& ctx, const Stage& stage, const Setting& setting, uint32_t ground_px)
    : impl_(std::make_unique<Impl>(ctx, stage, setting, ground_px)) {}

GpuRunner::~GpuRunner() = default;

double GpuRunner::baseline_wall_ms() const {
    return impl_->baseline_wall_ms;
}

Measurement GpuRunner::run(const MethodVariant& method, const FrameCounts& plan) {
    if (impl_->baseline_wall_ms == 0 && method.family != "none") {
        MethodVariant none{"none", "none", "", KernelMethod::Sat};
        FrameCounts p = plan;
        p.frames = std::max(plan.frames, 10);
        impl_->baseline_wall_ms = std::max(run(none, p).wall.median, 1e-6);
    }
    Measurement m;
    auto kernel_ms = [](const std::map<std::string, double>& t) {
        double sum = 0;
        for (const auto& [name, ms] : t)
            sum += profile_category(name) == "kernel" ? ms : 0.0;
        return sum;
    };
    // The first warm-up frame decides how many frames a slow method gets: its kernel time by
    // timestamps or by the clock, whichever is larger (timestamps can miss dispatches).
    const double stamped = kernel_ms(impl_->frame(method, m));
    const double first = std::max(stamped, impl_->last_wall_ms - impl_->baseline_wall_ms);
    int warmup = plan.warmup - 1, frames = plan.frames;
    if (first * plan.frames > plan.budget_ms) {
        warmup = 0;
        frames = std::clamp(int(plan.budget_ms / std::max(first, 1e-3)), plan.min_frames, plan.frames);
        if (first > plan.slow_frame_ms) frames = plan.slow_frames; // brute at 1024^2 r >= 16: seconds a frame
    }
    for (int i = 0; i < warmup; ++i)
        impl_->frame(method, m);

    std::map<std::string, std::vector<double>> by_pass;
    std::vector<double> kernel, sun, total, wall;
    for (int i = 0; i < frames; ++i) {
        const std::map<std::string, double> t = impl_->frame(method, m);
        double k = 0, s = 0, all = 0;
        for (const auto& [name, ms] : t) {
            by_pass[name].push_back(ms);
            const std::string c = profile_category(name);
            k += c == "kernel" ? ms : 0.0;
            s += c == "sun" ? ms : 0.0;
            all += ms;
        }
        kernel.push_back(k), sun.push_back(s), total.push_back(all), wall.push_back(impl_->last_wall_ms);
    }
    m.frames = frames;
    for (auto& [name, samples] : by_pass)
        m.passes[name] = profile::summarize(samples);
    m.kernel = profile::summarize(kernel);
    m.sun = profile::summarize(sun);
    m.total = profile::summarize(total);
    m.wall = profile::summarize(wall);
    m.kernel_wall_ms = std::max(0.0, m.wall.median - impl_->baseline_wall_ms);
    m.kernel_wall_p95 = std::max(0.0, m.wall.p95 - impl_->baseline_wall_ms);

    const std::vector<uint8_t> bytes = vk::download_image(impl_->ctx, impl_->ground, kCopySource);
    m.ground.resize(size_t(impl_->ground_px) * impl_->ground_px);
    std::memcpy(m.ground.data(), bytes.data(), std::min(bytes.size(), m.ground.size() * sizeof(float)));
    return m;
}

} // namespace kmr::bench
