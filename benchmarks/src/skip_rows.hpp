#pragma once
// The skip slice (--only skip): one row per skip rule of issue 6. Each times the frame under
// the rule's conditions with DappledSettings::skip_unneeded on and off by the CPU clock
// (lavapipe's timestamps miss some dispatches) and compares the two ground maps.

#include "komorebi/profile/stats.hpp"
#include "komorebi/vk/context.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

struct SkipRow {
    std::string rule;       ///< the skip rule
    std::string scene;      ///< what was rendered
    std::string on_passes;  ///< module passes that ran with the rules on
    std::string off_passes; ///< ... and off
    profile::Stats on, off; ///< frame milliseconds, CPU clock (record, submit, wait)
    /// Largest |V on - V off| over the ground map; < 0 when the two frames are not the
    /// same picture (the sun-down rule cannot be turned off).
    double max_abs_diff = -1;
    std::string note; ///< tiles skipped, casters culled, what "off" means
};

/// Runs every rule: `frames` timed frames each way after one warm-up frame; `quick` uses
/// ground maps of a quarter the size.
std::vector<SkipRow> run_skip_rows(const vk::Context& ctx, int frames, bool quick);

void write_skip_csv(const std::string& path, const std::vector<SkipRow>& rows);
/// The rows as a JSON array (bench.json "skip_rules").
nlohmann::json skip_json(const std::vector<SkipRow>& rows);
/// The Markdown table of the section (empty without rows).
std::string skip_markdown(const std::vector<SkipRow>& rows);

} // namespace kmr::bench
