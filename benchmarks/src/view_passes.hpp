#pragma once
// Where a per-pixel frame's time goes (--only view): the glade at eye level through
// kmr::Module, each pass timed by the CPU clock (HeadlessRequest::clock_passes: one
// submission a pass, since lavapipe's timestamps miss compute dispatches) next to the
// bytes its declared accesses touch (graph::pass_traffic), the device-independent work a
// GPU's time can be estimated from.

#include "komorebi/vk/context.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

/// One pass name of the frame (a name that runs once per level or slab sums them).
struct ViewPassRow {
    std::string pass;
    uint32_t runs = 0;      ///< times it ran in the frame
    double clock_ms = 0;    ///< median over the frames of its summed clock time
    double mib_read = 0;    ///< resources read, each once whole
    double mib_written = 0; ///< resources written, each once whole
};

/// The passes in the order they first run; `quick` renders 320x180.
std::vector<ViewPassRow> run_view_passes(const vk::Context& ctx, int frames, bool quick);

void write_view_passes_csv(const std::string& path, const std::vector<ViewPassRow>& rows);
nlohmann::json view_passes_json(const std::vector<ViewPassRow>& rows);
std::string view_passes_markdown(const std::vector<ViewPassRow>& rows);

} // namespace kmr::bench
