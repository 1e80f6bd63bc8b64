#pragma once
// The view slice (--only view): the per-pixel path as a host drives it, kmr::Module through
// the headless renderer, at eye level in a crown's shade (the samples' close-up camera).
// Rows vary one thing each: the scene (garden, glade, the 150 m forest), the view's pixels,
// the number of trees (forests of one density, 1 to 160 trees), and a still frame whose
// cascade levels are kept. Each row gives the frame time by the CPU clock and the work that
// does not depend on the device: texels of the levels' maps, the bytes those maps hold,
// texel reads per view pixel in view_visibility, transient memory.

#include "komorebi/profile/stats.hpp"
#include "komorebi/vk/context.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

struct ViewRow {
    std::string varies; ///< which axis the row belongs to: scene, pixels, trees, reuse
    std::string scene;
    uint32_t trees = 0;
    uint32_t view_w = 0, view_h = 0;
    bool still = false;         ///< a still frame after a computed one (its levels kept)
    std::string method;         ///< level 0's kernel method (auto resolved)
    std::string levels;         ///< per level: ground texel in mm and map size
    uint32_t levels_reused = 0; ///< of the levels in `levels`
    double level_mtexels = 0;   ///< texels of the maps the frame computed, millions
    /// MiB the computed levels' images hold: sums and T (16 B), nearest depths (8 B) and V
    /// (4 B) per texel; every method writes and reads at least these once.
    double level_mib = 0;
    double off_ground_share = 0; ///< of the view's surface pixels, those not on y = 0
    double reads_per_pixel = 0;  ///< texels view_visibility reads per surface pixel
    double transient_mib = 0;    ///< the frame's transient memory, aliased
    profile::Stats wall;         ///< frame ms, CPU clock (declare, record, submit, wait)
    double rmse = -1;            ///< against Embree at level 0's ground pixels; < 0 not measured
    size_t rmse_pixels = 0;
};

/// Every row: `frames` timed frames after one warm-up frame; `quick` renders two small rows
/// of the garden (computed and still) for the smoke test.
/// With `level_cache`, the computed rows' frames take the levels the module kept too (still
/// wind: every level after the first frame).
std::vector<ViewRow> run_view_rows(const vk::Context& ctx, int frames, bool quick, bool level_cache);

void write_view_csv(const std::string& path, const std::vector<ViewRow>& rows);
/// The rows as a JSON array (bench.json "view_rows").
nlohmann::json view_json(const std::vector<ViewRow>& rows);
/// The Markdown table of the section (empty without rows).
std::string view_markdown(const std::vector<ViewRow>& rows);

} // namespace kmr::bench
