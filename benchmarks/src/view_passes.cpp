#include "view_passes.hpp"

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/profile/stats.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "scene_setup.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kmr::bench {

std::vector<ViewPassRow> run_view_passes(const vk::Context& ctx, int frames, bool quick) {
    std::printf("view passes: glade, clocked\n");
    std::fflush(stdout);
    const scene::Scene glade = scene::procedural_glade(1);
    const sun::SunFrame sun = sun::make_sun_frame(60.0, 180.0);
    HeadlessRequest r;
    r.settings.sun_elevation_deg = 60.0;
    r.settings.sun_azimuth_deg = 180.0;
    r.view_width = quick ? 320 : 1280;
    r.view_height = quick ? 180 : 720;
    r.camera = samples::close_up_camera(samples::canopy_view(glade, sun));
    r.clock_passes = true;
    HeadlessRenderer renderer(ctx, glade, sun::Shape::disk(),
                              {std::round(r.camera.position.x), 0.0, std::round(r.camera.position.z)});
    renderer.run(r); // warm-up
    r.frames = uint32_t(frames);
    const HeadlessResult res = renderer.run(r);

    std::vector<ViewPassRow> rows;
    std::map<std::string, size_t> index;
    for (const graph::PassTraffic& t : res.traffic) {
        auto [it, added] = index.emplace(t.name, rows.size());
        if (added) rows.push_back({t.name});
        ViewPassRow& row = rows[it->second];
        ++row.runs;
        row.mib_read += double(t.bytes_read) / (1 << 20);
        row.mib_written += double(t.bytes_written) / (1 << 20);
    }
    for (ViewPassRow& row : rows) {
        std::vector<double> per_frame;
        for (const std::vector<graph::PassTiming>& f : res.clocked_frames) {
            double ms = 0;
            for (const graph::PassTiming& t : f)
                ms += t.name == row.pass ? t.gpu_ms : 0.0;
            per_frame.push_back(ms);
        }
        row.clock_ms = profile::summarize(per_frame).median;
    }
    return rows;
}

void write_view_passes_csv(const std::string& path, const std::vector<ViewPassRow>& rows) {
    std::ofstream out(path);
    out << "pass,runs,clock_ms_median,mib_read,mib_written\n";
    for (const ViewPassRow& r : rows)
        out << r.pass << "," << r.runs << "," << r.clock_ms << "," << r.mib_read << "," << r.mib_written << "\n";
}

nlohmann::json view_passes_json(const std::vector<ViewPassRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const ViewPassRow& r : rows)
        a.push_back({{"pass", r.pass},
                     {"runs", r.runs},
                     {"clock_ms_median", r.clock_ms},
                     {"mib_read", r.mib_read},
                     {"mib_written", r.mib_written}});
    return a;
}

std::string view_passes_markdown(const std::vector<ViewPassRow>& rows) {
    if (rows.empty()) return "";
    std::ostringstream o;
    o << "#### Where the glade's eye-level frame goes (each pass by the CPU clock, one submission a pass; bytes its "
         "declared accesses touch, each resource once)\n\n"
      << "| pass | runs | ms | MiB read | MiB written |\n|---|---:|---:|---:|---:|\n";
    double total = 0;
    for (const ViewPassRow& r : rows) {
        char line[256];
        std::snprintf(line, sizeof line, "| %s | %u | %.1f | %.1f | %.1f |\n", r.pass.c_str(), r.runs, r.clock_ms,
                      r.mib_read, r.mib_written);
        o << line;
        total += r.clock_ms;
    }
    char line[96];
    std::snprintf(line, sizeof line, "| all passes | | %.0f | | |\n\n", total);
    o << line;
    return o.str();
}

} // namespace kmr::bench
