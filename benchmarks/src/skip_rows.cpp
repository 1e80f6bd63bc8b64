#include "skip_rows.hpp"

#include "frame/dappled_light.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_loop.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_setup.hpp"
#include "scenes.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kmr::bench {

namespace {

/// One way of running a rule's frame: the frame times, the ground map and what ran.
struct Trial {
    profile::Stats wall;
    FloatImage ground;
    std::string passes;
    DappledFrame frame;
    TileCounts tiles;
};

/// The module's passes in the order they ran, from the compiled graph's text dump
/// ("  [3] kernel.sat (compute)"); the ground map and the read-back are the harness's.
std::string module_passes(const std::string& graph_text) {
    std::istringstream lines(graph_text);
    std::string out;
    for (std::string line; std::getline(lines, line);) {
        const size_t open = line.find("] "), paren = line.find(" (");
        if (line.rfind("  [", 0) != 0 || open == std::string::npos || paren == std::string::npos) continue;
        const std::string name = line.substr(open + 2, paren - open - 2);
        if (name.rfind("sun", 0) == 0 || name.rfind("kernel", 0) == 0) out += (out.empty() ? "" : ", ") + name;
    }
    return out.empty() ? "none" : out;
}

/// A scene, its receivers and settings, rendered headless (module passes + ground map).
struct Case {
    std::string rule, scene_name, note;
    scene::Scene scene;
    DappledSettings settings;
    uint32_t ground_px = 512;
    bool count_tiles = false;
};

/// One way of running a case: its own renderer, so that on and off keep their caches.
class Runner {
  public:
    Runner(const vk::Context& ctx, const Case& c, bool skip)
        : renderer_(ctx, c.scene, sun::Shape::disk(), origin_of(c.settings.receivers)) {
        request_.settings = c.settings;
        request_.settings.skip_unneeded = skip;
        request_.ground_width = request_.ground_height = c.ground_px;
        request_.count_tiles = c.count_tiles;
        renderer_.run(request_); // warm-up: pipelines, transients, span tables
    }
    /// One frame; its CPU-clock time (declare, record, submit, wait) joins the samples.
    void frame() {
        HeadlessResult res = renderer_.run(request_);
        ms_.push_back(res.profile.cpu().median);
        last_.ground = std::move(res.ground);
        last_.passes = module_passes(res.graph_text);
        last_.frame = res.last_frame;
        last_.tiles = res.tiles;
    }
    Trial result() const {
        Trial t = last_;
        t.wall = profile::summarize(ms_);
        return t;
    }

  private:
    static glm::dvec3 origin_of(const GroundRect& r) {
        return {std::round(0.5 * (r.x0 + r.x1)), 0.0, std::round(0.5 * (r.z0 + r.z1))};
    }
    HeadlessRenderer renderer_;
    HeadlessRequest request_;
    std::vector<double> ms_;
    Trial last_;
};

/// Frames of `a` and `b` in turn, so that the other work sharing the machine weighs on both alike.
std::pair<Trial, Trial> run_interleaved(const vk::Context& ctx, const Case& a, bool a_skip, const Case& b, bool b_skip,
                                        int frames) {
    Runner ra(ctx, a, a_skip), rb(ctx, b, b_skip);
    for (int i = 0; i < frames; ++i) {
        ra.frame();
        rb.frame();
    }
    return {ra.result(), rb.result()};
}

/// The kernel passes' cost by the CPU clock, as gpu_runner.cpp measures it: a frame's submit-
/// to-fence time minus that of the same frame with the kernel passes culled (the ground map
/// samples the sun map instead). Medians over `frames` rounds of (rules on, off, no kernel).
struct KernelCost {
    double on = 0, off = 0;
};

KernelCost kernel_cost(const vk::Context& ctx, const Case& c, int frames) {
    const GroundRect& r = c.settings.receivers;
    GpuScene scene(ctx, c.scene, {std::round(0.5 * (r.x0 + r.x1)), 0.0, std::round(0.5 * (r.z0 + r.z1))});
    DappledLight dappled(ctx, scene, sun::Shape::disk());
    vk::Image ground(ctx,
                     {c.ground_px, c.ground_px, GroundMapPass::kFormat, VK_IMAGE_USAGE_STORAGE_BIT, 1, "skip.ground"});
    std::array<std::unique_ptr<FrameLoop>, 3> loops; // one per graph shape: warm caches
    std::array<std::vector<double>, 3> ms;
    auto frame = [&](int variant) { // 0: rules on, 1: off, 2: on without the kernel passes
        DappledSettings s = c.settings;
        s.skip_unneeded = variant != 1;
        if (!loops[variant]) loops[variant] = std::make_unique<FrameLoop>(ctx);
        return loops[variant]
            ->run([&](graph::RenderGraph& g) {
                DappledFrame f = dappled.add_passes(g, s);
                if (variant == 2) f.visibility = f.sun_map;
                graph::ImportedImage imp{
                    ground.handle(),
                    ground.view(),
                    {c.ground_px, c.ground_px, GroundMapPass::kFormat, 1, ground.desc().usage},
                    {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED},
                    {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_IMAGE_LAYOUT_GENERAL}};
                g.mark_output(dappled.add_ground_map(g, f, r, g.import_image("ground", imp)));
            })
            .submit_ms;
    };
    for (int v = 0; v < 3; ++v)
        frame(v); // warm-up
    for (int i = 0; i < frames; ++i)
        for (int v = 0; v < 3; ++v)
            ms[v].push_back(frame(v));
    const double none = profile::summarize(ms[2]).median;
    return {profile::summarize(ms[0]).median - none, profile::summarize(ms[1]).median - none};
}

double max_abs_diff(const FloatImage& a, const FloatImage& b) {
    if (a.values.size() != b.values.size()) return -1;
    double d = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        d = std::max(d, double(std::abs(a.values[i] - b.values[i])));
    return d;
}

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
    return text;
}

SkipRow headless_row(const vk::Context& ctx, const Case& c, int frames) {
    std::printf("skip: %s (%s)\n", c.rule.c_str(), c.scene_name.c_str());
    std::fflush(stdout);
    const auto [on, off] = run_interleaved(ctx, c, true, c, false, frames);
    SkipRow row{c.rule, c.scene_name, on.passes, off.passes, on.wall, off.wall, max_abs_diff(on.ground, off.ground),
                c.note};
    auto note = [&](const std::string& text) { row.note += (row.note.empty() ? "" : "; ") + text; };
    if (on.frame.active)
        note("sun map " + std::to_string(on.frame.ls.width) + "x" + std::to_string(on.frame.ls.height) + ", " +
             kernel_method_name(on.frame.method) + ", kernels up to " +
             std::to_string(on.frame.ls.max_kernel_radius_texels).substr(0, 4) + " texels");
    if (c.count_tiles) {
        note(percent(on.tiles.skipped_fraction()) + " of " + std::to_string(on.tiles.total()) + " tiles skipped (" +
             std::to_string(on.tiles.open) + " open, " + std::to_string(on.tiles.opaque) + " opaque)");
        const KernelCost k = kernel_cost(ctx, c, frames);
        char text[160];
        std::snprintf(text, sizeof text,
                      "kernel passes alone (frame minus the kernel-less frame): on %.1f ms, off %.1f ms", k.on, k.off);
        note(text);
    }
    if (off.frame.casters_drawn != on.frame.casters_drawn)
        note(std::to_string(on.frame.casters_drawn) + " of " + std::to_string(off.frame.casters_drawn) +
             " casting meshes drawn");
    if (!on.frame.skipped.empty()) note("on: " + on.frame.skipped);
    return row;
}

/// "Nothing changed" lives in kmr::Module: record() the same still frame again and again.
SkipRow reuse_row(const vk::Context& ctx, const scene::Scene& garden, const DappledSettings& settings, int frames,
                  const std::string& scene_name) {
    std::printf("skip: nothing changed (%s)\n", scene_name.c_str());
    std::fflush(stdout);
    // A module for each way, frames in turn: an off frame is a computed frame, so on and off
    // cannot share one module without making every on frame compute again.
    const GroundRect& rect = settings.receivers;
    const glm::dvec3 origin(0.5 * (rect.x0 + rect.x1), 0, 0.5 * (rect.z0 + rect.z1));
    Module on_module(ctx, garden, sun::ShapeDesc{}, origin), off_module(ctx, garden, sun::ShapeDesc{}, origin);
    FrameLoop frames_loop(ctx);
    // One frame, as the headless rows time it: record the module's commands (none when
    // reused), submit, wait.
    auto frame = [&](Module& module, const DappledSettings& s, int* reused) {
        return frames_loop.run_commands([&](VkCommandBuffer cmd) { *reused += module.record(cmd, s).reused ? 1 : 0; });
    };
    DappledSettings on_settings = settings, off_settings = settings;
    off_settings.skip_unneeded = false;
    int reused_on = 0, reused_off = 0;
    frame(on_module, on_settings, &reused_on);    // computes the frame the next ones reuse
    frame(off_module, off_settings, &reused_off); // warm-up
    std::vector<double> on_ms, off_ms;
    for (int i = 0; i < frames; ++i) {
        on_ms.push_back(frame(on_module, on_settings, &reused_on));
        off_ms.push_back(frame(off_module, off_settings, &reused_off));
    }
    SkipRow row;
    row.rule = "nothing changed";
    row.scene = scene_name;
    row.on = profile::summarize(on_ms);
    row.off = profile::summarize(off_ms);
    row.on_passes = reused_on == frames ? "none" : "some";
    row.off_passes = "sun, kernel.sat_rows, kernel.sat_columns, kernel.sat, visibility.export";
    row.note = "kmr::Module::record(), still wind: " + std::to_string(reused_on) + " of " + std::to_string(frames) +
               " frames reused with the rules on, " + std::to_string(reused_off) +
               " off; V equal bit for bit (reuse_test.cpp)";
    return row;
}

/// A sparse canopy: the maple's crown with a fifth of its leaves.
scene::Scene sparse_maple() {
    scene::TreeParams p = scene::tree_preset("maple");
    p.leaves /= 5;
    return scene::procedural_tree(p, 1);
}

/// Every row runs sat: the method the tiles serve, and what auto ran on these scenes before
/// it learned to pick layered (whose joint pass takes tens of seconds a frame here).
DappledSettings sample_settings(const scene::Scene& s, double elevation, uint32_t ground_px) {
    DappledSettings d;
    d.method = KernelMethod::Sat;
    d.sun_elevation_deg = elevation;
    d.sun_azimuth_deg = 180;
    d.receivers = shadow_footprint(samples::raised_caster_bounds(s), sun::make_sun_frame(60, 180));
    d.ground_texel = std::min(d.receivers.width(), d.receivers.depth()) / ground_px;
    return d;
}

} // namespace

std::vector<SkipRow> run_skip_rows(const vk::Context& ctx, int frames, bool quick) {
    const scene::Scene garden = scene::sample_garden();
    // Ground maps: full size, or a quarter for the smoke test.
    auto px = [quick](uint32_t n) { return quick ? n / 4 : n; };
    auto sq = [](uint32_t n) { return ", " + std::to_string(n) + "²"; };
    const std::string sample =
        "sample garden, komorebi-render's default receivers (shadow footprint, sun 60° S)" + sq(px(1024));
    std::vector<SkipRow> rows;

    // Sun below the horizon: the rule cannot be off (there is no light space); "off" is the
    // same receivers with a low sun instead, what the frame costs when it has to run.
    {
        Case down{"sun below the horizon", sample, "", garden, sample_settings(garden, -5, px(1024)), px(1024)};
        std::printf("skip: %s\n", down.rule.c_str());
        Case low = down;
        low.settings.sun_elevation_deg = 15;
        const auto [on, off] = run_interleaved(ctx, down, true, low, true, frames);
        rows.push_back({down.rule, sample, on.passes, off.passes, on.wall, off.wall, -1,
                        "not switchable: off = the same receivers with the sun 15° up (map " +
                            std::to_string(off.frame.ls.width) + "x" + std::to_string(off.frame.ls.height) + ")"});
    }
    {
        Case c{"no caster in the way",
               "sample garden, a 3 m square 10 m south-east of the trees" + sq(px(512)),
               "",
               garden,
               sample_settings(garden, 60, px(512)),
               px(512)};
        c.settings.receivers = {12, 12, 15, 15};
        c.settings.ground_texel = 3.0 / px(512);
        rows.push_back(headless_row(ctx, c, frames));
    }
    {
        Case c{"kernels under half a texel",
               "sample garden, default receivers at 50 cm ground texels (a far LOD)" + sq(px(512)),
               "",
               garden,
               sample_settings(garden, 60, px(512)),
               px(512)};
        c.settings.ground_texel = 0.5;
        rows.push_back(headless_row(ctx, c, frames));
    }
    {
        DappledSettings s = sample_settings(garden, 60, px(768));
        s.receivers = {-4.5, -7, -1.5, -4}; // the README's maple crop
        s.ground_texel = 3.0 / px(768);
        rows.push_back(reuse_row(ctx, garden, s, frames, "sample garden, the maple crop (3 m)" + sq(px(768))));
    }
    {
        // sat answers a uniform footprint per texel in O(1) already, so the tiles save it
        // little; brute gathers O(r^2) taps at every texel, so it is where they pay.
        const scene::Scene sparse = sparse_maple();
        const std::string sparse_name =
            "sparse canopy (the maple with 2800 leaves), its shadow footprint" + sq(px(1024));
        for (KernelMethod method : {KernelMethod::Sat, KernelMethod::Brute}) {
            const std::string rule = "uniform tiles (min/max through the SAT)",
                              by = std::string(", ") + kernel_method_name(method);
            Case c{rule, sample + by, "", garden, sample_settings(garden, 60, px(1024)), px(1024), true};
            Case s{rule, sparse_name + by, "", sparse, sample_settings(sparse, 60, px(1024)), px(1024), true};
            c.settings.method = s.settings.method = method;
            rows.push_back(headless_row(ctx, c, frames));
            rows.push_back(headless_row(ctx, s, frames));
        }
    }
    {
        Case c{"casters outside the light volume",
               "sample garden, the maple crop (3 m)" + sq(px(768)),
               "",
               garden,
               sample_settings(garden, 60, px(768)),
               px(768)};
        c.settings.receivers = {-4.5, -7, -1.5, -4};
        c.settings.ground_texel = 3.0 / px(768);
        rows.push_back(headless_row(ctx, c, frames));
    }
    return rows;
}

void write_skip_csv(const std::string& path, const std::vector<SkipRow>& rows) {
    std::ofstream o(path);
    o << "rule,scene,on_passes,off_passes,frames,on_ms_median,on_ms_p95,off_ms_median,off_ms_p95,saved_ms,"
         "max_abs_diff,note\n";
    auto q = [](const std::string& s) { return "\"" + s + "\""; };
    for (const SkipRow& r : rows)
        o << q(r.rule) << ',' << q(r.scene) << ',' << q(r.on_passes) << ',' << q(r.off_passes) << ',' << r.on.count
          << ',' << r.on.median << ',' << r.on.p95 << ',' << r.off.median << ',' << r.off.p95 << ','
          << r.off.median - r.on.median << ',' << r.max_abs_diff << ',' << q(r.note) << '\n';
    if (!o) throw InputError("cannot write '" + path + "'");
}

nlohmann::json skip_json(const std::vector<SkipRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const SkipRow& r : rows)
        a.push_back({{"rule", r.rule},
                     {"scene", r.scene},
                     {"on_passes", r.on_passes},
                     {"off_passes", r.off_passes},
                     {"frames", r.on.count},
                     {"on_ms", {{"median", r.on.median}, {"p95", r.on.p95}, {"min", r.on.min}}},
                     {"off_ms", {{"median", r.off.median}, {"p95", r.off.p95}, {"min", r.off.min}}},
                     {"max_abs_diff", r.max_abs_diff},
                     {"note", r.note}});
    return a;
}

std::string skip_markdown(const std::vector<SkipRow>& rows) {
    if (rows.empty()) return "";
    auto ms = [](double v) {
        char t[32];
        std::snprintf(t, sizeof t, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", v);
        return std::string(t);
    };
    std::ostringstream o;
    o << "#### Skip rules (sat; frame ms by the CPU clock, median of " << rows.front().on.count
      << " frames, on and off in turn; on / off = DappledSettings::skip_unneeded)\n\n"
      << "| rule | scene | passes on | passes off | on ms | off ms | off / on | max \\|ΔV\\| | notes |\n"
      << "|---|---|---|---|---:|---:|---:|---:|---|\n";
    for (const SkipRow& r : rows) {
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, "%.1f×", r.on.median > 0 ? r.off.median / r.on.median : 0.0);
        char diff[32];
        if (r.max_abs_diff < 0)
            std::snprintf(diff, sizeof diff, "–");
        else
            std::snprintf(diff, sizeof diff, "%.2g", r.max_abs_diff);
        o << "| " << r.rule << " | " << r.scene << " | " << r.on_passes << " | " << r.off_passes << " | "
          << ms(r.on.median) << " | " << ms(r.off.median) << " | " << ratio << " | " << diff << " | " << r.note
          << " |\n";
    }
    return o.str() + "\n";
}

} // namespace kmr::bench
