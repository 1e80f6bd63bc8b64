#include "walk_rows.hpp"

#include "komorebi/base/error.hpp"

#include <cstdlib>
#include <fstream>

namespace kmr::bench {

namespace {

WalkRow run_one(const std::string& walkthrough, const std::string& out, const std::string& scene,
                const std::string& refresh, int frames, const std::string& size) {
    std::string tag = scene + "_" + refresh;
    for (char& c : tag)
        if (c == ':' || c == ',') c = '_';
    const std::string dir = out + "/walk_" + tag;
    const std::string cmd = "'" + walkthrough + "' --headless --scene builtin:" + scene +
                            " --camera-path walk --wind 1 --require-clean-validation --frames " +
                            std::to_string(frames) + " --size " + size +
                            (refresh == "default" ? std::string() : " --wind-refresh " + refresh) + " --out '" + dir +
                            "' 2> '" + dir + ".log'";
    if (std::system(cmd.c_str()) != 0) throw RuntimeError("walk slice: '" + cmd + "' failed (see " + dir + ".log)");
    std::ifstream in(dir + "/profile.json");
    const nlohmann::json p = nlohmann::json::parse(in);
    const nlohmann::json& facts = p["facts"];
    WalkRow r;
    r.scene = scene;
    r.wind_refresh = refresh;
    r.frame_ms = p["cpu_ms_median"].get<double>();
    r.levels = facts["levels_per_frame"].get<double>();
    r.computed = facts["levels_computed_per_frame"].get<double>();
    r.rendered = facts["texels_rendered_per_frame"].get<double>();
    r.filtered = facts["texels_filtered_per_frame"].get<double>();
    r.kept = facts["texels_kept_per_frame"].get<double>();
    return r;
}

} // namespace

std::vector<WalkRow> run_walk_rows(const std::string& walkthrough, const std::string& out, bool quick, int frames,
                                   const std::string& size) {
    std::vector<WalkRow> rows;
    const std::vector<std::string> scenes =
        quick ? std::vector<std::string>{"glade"} : std::vector<std::string>{"glade", "forest", "forest:10000,1000"};
    for (const std::string& scene : scenes)
        for (const char* refresh : {"1,1,1,1", "default"})
            rows.push_back(run_one(walkthrough, out, scene, refresh, frames, size));
    return rows;
}

void write_walk_csv(const std::string& path, const std::vector<WalkRow>& rows) {
    std::ofstream out(path);
    out << "scene,wind_refresh,frame_ms_median,levels_per_frame,levels_computed_per_frame,texels_rendered_per_frame,"
           "texels_filtered_per_frame,texels_kept_per_frame\n";
    for (const WalkRow& r : rows)
        out << "\"" << r.scene << "\",\"" << r.wind_refresh << "\"," << r.frame_ms << "," << r.levels << ","
            << r.computed << "," << r.rendered << "," << r.filtered << "," << r.kept << "\n";
}

nlohmann::json walk_json(const std::vector<WalkRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const WalkRow& r : rows)
        a.push_back({{"scene", r.scene},
                     {"wind_refresh", r.wind_refresh},
                     {"frame_ms_median", r.frame_ms},
                     {"levels_per_frame", r.levels},
                     {"levels_computed_per_frame", r.computed},
                     {"texels_rendered_per_frame", r.rendered},
                     {"texels_filtered_per_frame", r.filtered},
                     {"texels_kept_per_frame", r.kept}});
    return a;
}

} // namespace kmr::bench
