#pragma once
// The view's run time against its error (--only pareto): every method and setting (hard;
// pcss with 16, 32 and 64 filter taps; sat; separable of rank 1, 2 and 4; layered with 2, 4
// and 8 slabs; auto) on three of our scenes of different kinds, at 1280 x 720, eye level in
// a crown's shade. Per scene and kind of receiver (the ground 2-12 m ahead, a table top
// under the crown, a trunk's sunny side, any surface off the ground; and all of a scene's
// together), the frame's CPU-clock
// median against the RMSE and the bias of V at those pixels against the Embree reference, and
// which settings are on the Pareto front (no other is both faster and more accurate).

#include "komorebi/profile/stats.hpp"
#include "komorebi/vk/context.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

struct ParetoRow {
    std::string scene;
    std::string receivers;     ///< which pixels the error is measured at
    std::string method;        ///< the setting: "pcss 32", "layered 4", "auto", ...
    std::string level0;        ///< what level 0 ran, and how it evaluated receivers off the ground
    profile::Stats wall;       ///< frame ms, CPU clock, every level computed
    double rmse = 0, bias = 0; ///< of V against Embree, its sampling noise taken out of the RMSE
    size_t pixels = 0;
    bool on_front = false; ///< no setting of the same scene is both faster and more accurate here
};

/// Every row: `frames` timed frames after one warm-up frame per setting; `quick`: one scene
/// at 320 x 180 with four settings, for the smoke test. With `level_cache`, frames take the
/// levels the module kept (still wind: every level after the first frame).
std::vector<ParetoRow> run_view_pareto(const vk::Context& ctx, int frames, bool quick, bool level_cache);

void write_pareto_csv(const std::string& path, const std::vector<ParetoRow>& rows);
nlohmann::json pareto_json(const std::vector<ParetoRow>& rows);
/// The Markdown section (empty without rows): per scene and receivers, the front and where auto sits.
std::string pareto_markdown(const std::vector<ParetoRow>& rows);

} // namespace kmr::bench
