#pragma once
// The forest slice: instanced forests of 1 to 10 000 trees at one density, each rendered at
// eye level by komorebi-render in a process of its own (so that peak RSS, start-up and device
// memory are that forest's alone), beside the sample garden in the same sitting.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kmr::bench {

struct ForestRow {
    std::string scene;                              ///< "garden" or "forest:TREES,SIDE"
    int trees = 0;                                  ///< 0 for the garden
    double side_m = 0;                              ///< the forest's square
    double frame_ms = 0;                            ///< median frame by the CPU clock
    double startup_s = 0;                           ///< load and set-up before the first frame
    double peak_rss_mib = 0;                        ///< the process's
    double device_mib = 0;                          ///< the allocator's own peak count
    double view_triangles = 0, level_triangles = 0; ///< drawn after culling: by each view pass, by all levels
    double view_instances = 0, level_instances = 0;
    double far_instances = 0; ///< drawn into the far field (0: none, or the kept one)
};

/// Runs the garden and each forest size (quick: 1 and 100 trees) with `render`
/// (komorebi-render's path) for `frames` frames, writing pictures and profiles under `out`.
std::vector<ForestRow> run_forest_rows(const std::string& render, const std::string& out, bool quick, int frames);

void write_forest_csv(const std::string& path, const std::vector<ForestRow>& rows);
nlohmann::json forest_json(const std::vector<ForestRow>& rows);

} // namespace kmr::bench
