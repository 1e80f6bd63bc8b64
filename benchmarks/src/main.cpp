// komorebi-bench: run time against error for every sun-kernel method and the PCSS
// baseline, cost growth with pixels and kernel radius, the thesis's table 4.2, closeness
// to the machine's copy bandwidth and a whole frame. Writes bench.csv, bench.json,
// BENCHMARKS.section.md and the plots (plots.py) into --out. Exit codes: 0 success, 2 bad
// arguments, 1 failures at run time (and validation messages with
// --require-clean-validation).

#include "errors.hpp"
#include "gpu_runner.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"
#include "machine.hpp"
#include "option_values.hpp"
#include "report.hpp"
#include "scenes.hpp"
#include "sweep.hpp"
#include "whole_frame.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <new>
#include <thread>

namespace {

using namespace kmr;
using namespace kmr::bench;

struct Options {
    bool quick = false;
    std::string out = "bench-out";
    std::string device;
    std::vector<std::string> only;     ///< slices to run (empty: all)
    std::vector<std::string> methods;  ///< method variants to run, by name (empty: all)
    std::vector<std::string> settings; ///< run a setting only if its key contains one of these
    int reference_samples = 0;         ///< 0: mode default
    bool plots = true;
    bool require_clean_validation = false;
    bool level_cache = false; ///< the view slices' frames take the levels the module kept
};

std::string read_first(const char* path, const char* key) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        if (!key || line.rfind(key, 0) == 0) {
            const size_t colon = line.find(':');
            return key && colon != std::string::npos ? line.substr(line.find_first_not_of(" \t", colon + 1)) : line;
        }
    return "?";
}

std::string machine_text() {
    return read_first("/proc/cpuinfo", "model name") + ", " + std::to_string(std::thread::hardware_concurrency()) +
           " cores, " + read_first("/proc/meminfo", "MemTotal");
}

std::string load_average() {
    const std::string l = read_first("/proc/loadavg", nullptr);
    return l.substr(0, l.find(' ', l.find(' ', l.find(' ') + 1) + 1)); // 1, 5 and 15 minutes
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    return buf;
}

const char* validation_name(vk::Validation v) {
    return v == vk::Validation::Off ? "off" : v == vk::Validation::On ? "on" : "sync";
}

int run(int argc, char** argv) {
    Options o;
    CLI::App app{"komorebi-bench: time and error of every sun-kernel method, the PCSS baseline and a whole frame"};
    app.add_flag("--quick", o.quick, "small sweep for the smoke test (under 3 minutes on 2 cores)");
    app.add_option("--out", o.out, "output folder (created)");
    app.add_option("--device", o.device, "Vulkan device index or name substring");
    const std::vector<std::string> slice_names{"radius", "size", "thesis", "shape",  "stacked", "frame",
                                               "skip",   "view", "pareto", "forest", "walk"};
    std::string slices_help = "slices to run:";
    for (const std::string& name : slice_names)
        slices_help += (name == slice_names.front() ? " " : ", ") + name;
    app.add_option("--only", o.only, slices_help)->delimiter(',')->check(CLI::IsMember(slice_names));
    app.add_option("--methods", o.methods,
                   "method variants to run, by name (sat, brute, auto, separable.k4, layered.K2, pcss32, ...)")
        ->delimiter(',');
    app.add_option(
           "--settings", o.settings,
           "run only the settings whose key (e.g. radius/random_plate/1024/r16/e90/a180/disk) contains one of these")
        ->delimiter(',');
    app.add_option("--reference-samples", o.reference_samples,
                   "sun directions per reference pixel (quick 64, full 1024)")
        ->check(CLI::Range(1, 1 << 16));
    std::string level_cache = "off";
    app.add_option("--level-cache", level_cache,
                   "on|off: the view and pareto slices' frames take the cascade levels the module kept (default off: "
                   "every frame computes every level)");
    app.add_flag("!--no-plots", o.plots, "skip the matplotlib plots");
    app.add_flag("--require-clean-validation", o.require_clean_validation,
                 "exit 1 when the validation layer reported anything");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        o.level_cache = samples::parse_on_off("--level-cache", level_cache);
    } catch (const InputError& e) {
        std::fprintf(stderr, "komorebi-bench: %s\n", e.what());
        return 2;
    }
    for (const std::string& name : o.methods) {
        bool known = false;
        for (const char* slice : {"radius", "size", "thesis", "shape", "stacked"})
            for (const MethodVariant& v : method_variants(o.quick, slice))
                known = known || v.name == name;
        if (!known) {
            std::fprintf(stderr,
                         "komorebi-bench: --methods: no method variant is called '%s' (e.g. sat, brute, auto, "
                         "separable.k4, layered.K4, pcss32)\n",
                         name.c_str());
            return 2;
        }
    }
    auto wanted = [&](const std::string& slice) {
        return o.only.empty() || std::find(o.only.begin(), o.only.end(), slice) != o.only.end();
    };
    for (const std::string& part : o.settings) {
        bool matches = false;
        for (const Setting& setting : slices(o.quick))
            matches = matches || (wanted(setting.slice) && setting.key().find(part) != std::string::npos);
        if (!matches) {
            std::fprintf(stderr,
                         "komorebi-bench: --settings: '%s' is in no key of the slices chosen (keys look like "
                         "radius/random_plate/1024/r16/e90/a180/disk)\n",
                         part.c_str());
            return 2;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    std::filesystem::create_directories(o.out);

    vk::ContextOptions ctx_options{"komorebi-bench"};
    ctx_options.device = o.device;
    vk::Context ctx(ctx_options);
    Report rep;
    rep.device = ctx.device_info().name;
    rep.mode = o.quick ? "quick" : "full";
    rep.validation = validation_name(ctx.validation());
    rep.machine = machine_text();
    rep.date = utc_now();
    rep.load_before = load_average();
    std::printf("komorebi-bench (%s): device %s, validation %s\nmachine: %s, load %s\n", rep.mode.c_str(),
                rep.device.c_str(), rep.validation.c_str(), rep.machine.c_str(), rep.load_before.c_str());
    if (ctx.validation() != vk::Validation::Off)
        std::printf("note: validation is on; the timings measure the validation layer too\n");

    FrameCounts plan;
    if (o.quick) plan = {1, 4, 5000, 2};
    const int samples = o.reference_samples ? o.reference_samples : o.quick ? 64 : 1024;
    const int ground_px = o.quick ? 64 : 128;

    // The machine's limit first, while nothing of ours is resident.
    rep.bandwidth = measure_bandwidth(ctx, o.quick ? (32ull << 20) : (256ull << 20), o.quick ? 3 : 10);
    std::printf("copy bandwidth: %.1f GB/s (read + written; %.1f ms for %llu MiB), fill %.1f GB/s\n",
                rep.bandwidth.copy_gbps, rep.bandwidth.copy_ms.median,
                static_cast<unsigned long long>(rep.bandwidth.bytes >> 20), rep.bandwidth.fill_gbps);

    if (wanted("frame")) {
        rep.frame = run_whole_frame(ctx, frame_setting(o.quick), o.quick ? FrameCounts{1, 4} : FrameCounts{3, 20});
        std::printf("whole frame %ux%u, sun map %ux%u (%s): median %.1f ms, p95 %.1f ms (CPU clock)\n",
                    rep.frame.setting.view_width, rep.frame.setting.view_height, rep.frame.map_w, rep.frame.map_h,
                    rep.frame.method.c_str(), rep.frame.wall.median, rep.frame.wall.p95);
    }

    if (wanted("skip")) {
        rep.skip = run_skip_rows(ctx, o.quick ? 1 : 7, o.quick);
        for (const SkipRow& r : rep.skip)
            std::printf("  %-40s on %8.2f ms, off %8.2f ms (median); max |dV| %g\n", r.rule.c_str(), r.on.median,
                        r.off.median, r.max_abs_diff);
    }

    if (wanted("view")) {
        rep.view = run_view_rows(ctx, o.quick ? 2 : 3, o.quick, o.level_cache);
        for (const ViewRow& r : rep.view)
            std::printf("  %-7s %-40s %4ux%-4u %s: %8.1f ms (median), %.2f M texels computed\n", r.varies.c_str(),
                        r.scene.c_str(), r.view_w, r.view_h, r.still ? "still" : "     ", r.wall.median,
                        r.level_mtexels);
        rep.view_passes = run_view_passes(ctx, o.quick ? 2 : 3, o.quick);
        for (const ViewPassRow& r : rep.view_passes)
            std::printf("  %-32s x%u %8.1f ms, %7.1f MiB read, %7.1f MiB written\n", r.pass.c_str(), r.runs, r.clock_ms,
                        r.mib_read, r.mib_written);
    }

    if (wanted("pareto")) {
        rep.pareto = run_view_pareto(ctx, o.quick ? 1 : 3, o.quick, o.level_cache);
        for (const ParetoRow& r : rep.pareto)
            std::printf("  %-24s %-28s %-12s %8.1f ms, RMSE %.4f, bias %+.4f%s\n", r.scene.c_str(), r.receivers.c_str(),
                        r.method.c_str(), r.wall.median, r.rmse, r.bias, r.on_front ? ", on the front" : "");
    }

    if (wanted("forest")) {
        // komorebi-render beside this binary, one process per forest.
        const std::string render = (std::filesystem::canonical("/proc/self/exe").parent_path() / "komorebi-render");
        rep.forest = run_forest_rows(render, o.out, o.quick, o.quick ? 2 : 4);
        const double garden = rep.forest.front().frame_ms;
        for (const ForestRow& r : rep.forest)
            std::printf("  %-22s frame %8.1f ms (%.2fx the garden's), start-up %5.1f s, peak RSS %7.1f MiB, device "
                        "%7.1f MiB; view %.0f instances / %.2f M triangles, levels %.0f / %.2f M\n",
                        r.scene.c_str(), r.frame_ms, r.frame_ms / garden, r.startup_s, r.peak_rss_mib, r.device_mib,
                        r.view_instances, r.view_triangles / 1e6, r.level_instances, r.level_triangles / 1e6);
    }

    if (wanted("walk")) {
        // komorebi-walkthrough beside this binary, one process per walk.
        const std::string walkthrough =
            (std::filesystem::canonical("/proc/self/exe").parent_path() / "komorebi-walkthrough");
        rep.walk = run_walk_rows(walkthrough, o.out, o.quick, o.quick ? 4 : 24, o.quick ? "426x240" : "1280x720");
        for (const WalkRow& r : rep.walk)
            std::printf("  walk %-18s wind refresh %-8s frame %8.1f ms; levels computed %.2f of %.2f a frame; texels "
                        "%.2f M rendered, at most %.2f M filtered, %.2f M kept a frame\n",
                        r.scene.c_str(), r.wind_refresh.c_str(), r.frame_ms, r.computed, r.levels, r.rendered / 1e6,
                        r.filtered / 1e6, r.kept / 1e6);
    }

    // Everything is written after each setting, so an interrupted full run keeps what it measured.
    auto write_outputs = [&] {
        rep.load_after = load_average();
        rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        rep.validation_errors = ctx.messages().errors;
        rep.validation_warnings = ctx.messages().warnings;
        write_csv(o.out + "/bench.csv", rep.rows);
        if (!rep.skip.empty()) write_skip_csv(o.out + "/skip.csv", rep.skip);
        if (!rep.view.empty()) write_view_csv(o.out + "/view.csv", rep.view);
        if (!rep.view_passes.empty()) write_view_passes_csv(o.out + "/view_passes.csv", rep.view_passes);
        if (!rep.pareto.empty()) write_pareto_csv(o.out + "/view_pareto.csv", rep.pareto);
        if (!rep.forest.empty()) write_forest_csv(o.out + "/forest.csv", rep.forest);
        if (!rep.walk.empty()) write_walk_csv(o.out + "/walk.csv", rep.walk);
        write_json(o.out + "/bench.json", rep);
        write_markdown(o.out + "/BENCHMARKS.section.md", rep, "");
    };
    ReferenceCache references(o.out + "/reference_cache", samples);
    bool fewer_frames = false;
    for (const Setting& setting : slices(o.quick)) {
        if (!wanted(setting.slice)) continue;
        if (!o.settings.empty() && std::none_of(o.settings.begin(), o.settings.end(), [&](const std::string& part) {
                return setting.key().find(part) != std::string::npos;
            }))
            continue;
        Stage stage;
        try {
            stage = build_stage(setting, KOMOREBI_SOURCE_DIR);
        } catch (const InputError& e) {
            rep.notes.push_back(setting.key() + " skipped: " + e.what());
            std::printf("skip %s: %s\n", setting.key().c_str(), e.what());
            continue;
        }
        const ReferenceMap& ref = references.get(setting.key(), stage, setting, ground_px);
        std::printf("%s: map %ux%u, r = %.2f texels (h %.3f m, sun %.4f deg), reference noise %.4f%s\n",
                    setting.key().c_str(), stage.ls.width, stage.ls.height, stage.radius_texels, stage.key_height,
                    stage.shape.radius_deg, ref.noise,
                    ref.seconds > 0 ? (" (" + std::to_string(int(ref.seconds)) + " s)").c_str() : " (cached)");
        std::fflush(stdout);
        GpuRunner runner(ctx, stage, setting, uint32_t(ground_px));
        for (const MethodVariant& method : method_variants(o.quick, setting.slice)) {
            if (!o.methods.empty() && std::find(o.methods.begin(), o.methods.end(), method.name) == o.methods.end())
                continue;
            // brute costs O(N r^2): ~4 minutes a frame at 1024^2 r = 64 or 4096^2 r = 16 here.
            if (!o.quick && method.family == "brute" &&
                double(setting.map_size) * setting.map_size * setting.radius_texels * setting.radius_texels >
                    1024.0 * 1024.0 * 32.0 * 32.0) {
                rep.notes.push_back(setting.key() + ": brute not run (over 1024^2 x 32^2 texel-taps, minutes a frame)");
                continue;
            }
            Row row;
            row.setting = setting;
            row.method = method;
            row.m = runner.run(method, plan);
            row.error = compare(row.m.ground, ref.values);
            row.ref_noise = ref.noise;
            row.sun_radius_deg = stage.shape.radius_deg;
            row.key_height = stage.key_height;
            row.radius_texels = stage.radius_texels;
            fewer_frames = fewer_frames || row.m.frames < plan.frames;
            std::printf("  %-13s %-9s kernel %8.2f ms (p95 %8.2f, %2d frames), by wall clock %8.2f ms; RMSE %.4f  "
                        "p99 %.4f  bias %+.4f\n",
                        method.name.c_str(), row.m.resolved.c_str(), row.m.kernel.median, row.m.kernel.p95,
                        row.m.frames, row.m.kernel_wall_ms, row.error.rmse, row.error.p99_abs, row.error.bias);
            std::fflush(stdout);
            rep.rows.push_back(std::move(row));
        }
        write_outputs();
    }
    if (fewer_frames)
        rep.notes.push_back("runs whose first frame exceeded " + std::to_string(int(plan.budget_ms / plan.frames)) +
                            " ms of kernel time (brute at large radii and maps) were timed over fewer frames "
                            "(the frames column, at least " +
                            std::to_string(plan.min_frames) + ")");

    vkDeviceWaitIdle(ctx.device());
    write_outputs();
    for (const Target& t : evaluate_targets(rep))
        if (t.evaluated)
            std::printf("target %-70s %s  [%s]\n", t.name.c_str(), t.holds ? "holds " : "MISSES", t.measured.c_str());
    if (o.plots) {
        const std::string cmd =
            "'" KOMOREBI_PLOT_PYTHON "' '" KOMOREBI_SOURCE_DIR "/benchmarks/plots.py' '" + o.out + "'";
        if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: the plots failed (%s)\n", cmd.c_str());
    }
    std::printf("wrote %s/bench.csv, bench.json, BENCHMARKS.section.md (%.0f s); validation messages %u\n",
                o.out.c_str(), rep.seconds, rep.validation_errors + rep.validation_warnings);
    if (o.require_clean_validation && rep.validation_errors + rep.validation_warnings > 0) return 1;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-bench: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) { // the loaders and the upload name what they allocate; this is the rest
        std::fprintf(stderr, "komorebi-bench: error: out of host memory (std::bad_alloc)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-bench: error: %s\n", e.what());
        return 1;
    }
}
