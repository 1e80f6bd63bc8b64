#include "forest_rows.hpp"

#include "komorebi/base/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace kmr::bench {

namespace {

/// The forests' square for `trees` at one tree per 100 m^2 (10 000 over 1 km), at least 40 m.
double forest_side(int trees) {
    return std::max(40.0, 10.0 * std::sqrt(double(trees)));
}

ForestRow run_one(const std::string& render, const std::string& out, const std::string& scene, int frames) {
    const std::string stem = out + "/forest_" + (scene == "garden" ? std::string("garden") : scene.substr(7));
    const std::string profile = stem + ".json";
    // Eye level in a crown's shade (the render CLI's camera for built-in scenes), 1280x720.
    const std::string cmd = "'" + render + "' --scene builtin:" + scene + " --frames " + std::to_string(frames) +
                            " --clock-passes --image-out '" + stem + ".png' --profile-out '" + profile + "' 2> '" +
                            stem + ".log'";
    if (std::system(cmd.c_str()) != 0) throw RuntimeError("forest slice: '" + cmd + "' failed (see " + stem + ".log)");
    std::ifstream in(profile);
    const nlohmann::json p = nlohmann::json::parse(in);
    ForestRow r;
    r.scene = scene;
    r.frame_ms = p["cpu_ms_median"].get<double>();
    r.startup_s = p["facts"]["startup_s"].get<double>();
    r.peak_rss_mib = p["facts"]["peak_rss_mib"].get<double>();
    r.device_mib = p["facts"]["device_mib_peak"].get<double>();
    for (const auto& [consumer, counts] : p["draws"].items()) {
        const double instances = counts["instances"].get<double>(), triangles = counts["triangles"].get<double>();
        if (consumer == "view")
            r.view_instances = instances, r.view_triangles = triangles;
        else if (consumer == "far_field")
            r.far_instances = instances;
        else
            r.level_instances += instances, r.level_triangles += triangles;
    }
    return r;
}

} // namespace

std::vector<ForestRow> run_forest_rows(const std::string& render, const std::string& out, bool quick, int frames) {
    std::vector<ForestRow> rows{run_one(render, out, "garden", frames)};
    for (int trees : quick ? std::vector<int>{1, 100} : std::vector<int>{1, 100, 1000, 10000}) {
        const double side = forest_side(trees);
        char name[64];
        std::snprintf(name, sizeof name, "forest:%d,%.0f", trees, side);
        rows.push_back(run_one(render, out, name, frames));
        rows.back().trees = trees;
        rows.back().side_m = side;
    }
    return rows;
}

void write_forest_csv(const std::string& path, const std::vector<ForestRow>& rows) {
    std::ofstream out(path);
    out << "scene,trees,side_m,frame_ms_median,startup_s,peak_rss_mib,device_mib,view_instances,view_triangles,"
           "level_instances,level_triangles,far_instances\n";
    for (const ForestRow& r : rows)
        out << "\"" << r.scene << "\"," << r.trees << "," << r.side_m << "," << r.frame_ms << "," << r.startup_s << ","
            << r.peak_rss_mib << "," << r.device_mib << "," << r.view_instances << "," << r.view_triangles << ","
            << r.level_instances << "," << r.level_triangles << "," << r.far_instances << "\n";
}

nlohmann::json forest_json(const std::vector<ForestRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const ForestRow& r : rows)
        a.push_back({{"scene", r.scene},
                     {"trees", r.trees},
                     {"side_m", r.side_m},
                     {"frame_ms_median", r.frame_ms},
                     {"startup_s", r.startup_s},
                     {"peak_rss_mib", r.peak_rss_mib},
                     {"device_mib", r.device_mib},
                     {"view_instances", r.view_instances},
                     {"view_triangles", r.view_triangles},
                     {"level_instances", r.level_instances},
                     {"level_triangles", r.level_triangles},
                     {"far_instances", r.far_instances}});
    return a;
}

} // namespace kmr::bench
