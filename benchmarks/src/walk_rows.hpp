#pragma once
// The walk slice: komorebi-walkthrough flying its `walk` camera path with the wind blowing
// (--headless --camera-path walk --wind 1), a process per run, through the glade, the 150 m
// forest and the 10 000-tree card forest, with every level following the wind each frame
// (--wind-refresh 1,1,1,1) and with the default refresh, in turn in one sitting: frame time by
// the clock, cascade levels computed per frame and the texels they rendered and filtered.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

struct WalkRow {
    std::string scene;                           ///< builtin scene name
    std::string wind_refresh;                    ///< CascadeOptions::wind_refresh as given ("1,1,1,1", "default")
    double frame_ms = 0;                         ///< median frame by the CPU clock (with the wait)
    double levels = 0, computed = 0;             ///< cascade levels per frame, and of them computed anew
    double rendered = 0, filtered = 0, kept = 0; ///< texels per frame (filtered: at most, marked levels)
};

/// Runs the walk with `walkthrough` (its path) for `frames` frames at `size` ("1280x720"),
/// each scene with every level refreshed each frame and with the default; quick: the glade only.
std::vector<WalkRow> run_walk_rows(const std::string& walkthrough, const std::string& out, bool quick, int frames,
                                   const std::string& size);

void write_walk_csv(const std::string& path, const std::vector<WalkRow>& rows);
nlohmann::json walk_json(const std::vector<WalkRow>& rows);

} // namespace kmr::bench
