#pragma once
// What komorebi-bench writes into --out: bench.csv (one row per run), bench.json (the
// summary: device, bandwidth, targets, whole frame, every row with its per-pass times) and
// BENCHMARKS.section.md (the tables for BENCHMARKS.md). Plots come from plots.py.

#include "errors.hpp"
#include "forest_rows.hpp"
#include "gpu_runner.hpp"
#include "machine.hpp"
#include "skip_rows.hpp"
#include "sweep.hpp"
#include "view_pareto.hpp"
#include "view_passes.hpp"
#include "view_rows.hpp"
#include "walk_rows.hpp"

#include <map>
#include <string>
#include <vector>

namespace kmr::bench {

/// One (setting, method) run. Its cost, as tables, targets and the Pareto fronts use it, is
/// cost_ms(): the kernel's wall-clock time (Measurement::kernel_wall_ms), because lavapipe's
/// timestamps miss some compute dispatches (see BENCHMARKS.md); the CSV keeps both.
struct Row {
    Setting setting;
    MethodVariant method;
    Measurement m;
    ErrorStats error;
    double ref_noise = 0; ///< RMS sampling noise of the reference map
    double sun_radius_deg = 0;
    double key_height = 0;    ///< metres
    double radius_texels = 0; ///< achieved at the key occluder
};

/// What a run costs: the kernel passes' wall-clock milliseconds (median).
inline double cost_ms(const Row& r) {
    return r.m.kernel_wall_ms;
}

/// The whole frame: sample garden, view and sun map at the sizes of frame_setting().
struct FrameResult {
    FrameSetting setting;
    std::string method; ///< what auto resolved to
    uint32_t map_w = 0, map_h = 0;
    int frames = 0;
    std::map<std::string, profile::Stats> passes; ///< sun, kernel, lighting
    profile::Stats total;                         ///< sum of the pass timestamps
    profile::Stats wall;                          ///< CPU time of the whole frame (declare, record, submit, wait)
};

/// One target of issue 4, evaluated on this run's numbers.
struct Target {
    std::string name;
    std::string measured; ///< the number(s), as text
    std::string goal;
    bool holds = false;
    bool evaluated = false; ///< false when the run lacks the rows (quick mode)
};

struct Report {
    std::string device, date, mode, validation, machine, load_before, load_after;
    uint32_t validation_errors = 0, validation_warnings = 0;
    Bandwidth bandwidth;
    std::vector<Row> rows;
    FrameResult frame;
    std::vector<SkipRow> skip;            ///< the skip slice, one row per rule
    std::vector<ViewRow> view;            ///< the view slice
    std::vector<ViewPassRow> view_passes; ///< the view slice's glade frame, pass by pass
    std::vector<ParetoRow> pareto;        ///< the view's run time against its error
    std::vector<ForestRow> forest;        ///< the forest slice, the garden first
    std::vector<WalkRow> walk;            ///< the walk slice, every level each frame and the default in turn
    std::vector<std::string> notes;       ///< skipped settings and other caveats
    double seconds = 0;
};

/// Targets from the rows (ratios within this run).
std::vector<Target> evaluate_targets(const Report& report);

/// For each row: is it on its setting's time/RMSE Pareto front (no other method of the
/// same setting at least as fast and as accurate, and better in one)?
std::vector<bool> on_pareto_front(const std::vector<Row>& rows);
/// How many settings each method is on the front of.
std::map<std::string, int> pareto_counts(const std::vector<Row>& rows);

void write_csv(const std::string& path, const std::vector<Row>& rows);
void write_json(const std::string& path, const Report& report);
/// The BENCHMARKS.md section; plot links are relative to `plot_prefix`.
void write_markdown(const std::string& path, const Report& report, const std::string& plot_prefix);

} // namespace kmr::bench
