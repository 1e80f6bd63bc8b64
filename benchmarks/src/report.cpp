#include "report.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace kmr::bench {

namespace {

std::string num(double v, int digits = 2) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

/// Milliseconds with about three significant digits.
std::string ms(double v) {
    return v >= 100 ? num(v, 0) : v >= 10 ? num(v, 1) : num(v, 2);
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    if (!out || !(out << text)) throw InputError("cannot write '" + path + "'");
}

/// A Markdown table from a header row and body rows.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& body) {
    std::string s = "|";
    for (const std::string& h : header)
        s += " " + h + " |";
    s += "\n|";
    for (size_t i = 0; i < header.size(); ++i)
        s += i == 0 ? "---|" : "---:|";
    s += "\n";
    for (const auto& row : body) {
        s += "|";
        for (const std::string& c : row)
            s += " " + c + " |";
        s += "\n";
    }
    return s + "\n";
}

/// Method names of `rows` (filtered by `keep`) in first-seen order.
template <typename Keep> std::vector<std::string> methods_of(const std::vector<Row>& rows, Keep keep) {
    std::vector<std::string> names;
    for (const Row& r : rows)
        if (keep(r) && std::find(names.begin(), names.end(), r.method.name) == names.end())
            names.push_back(r.method.name);
    return names;
}

/// A method x column table of one slice: `column` names a row's column, `cell` formats it.
template <typename Keep, typename Column, typename Cell>
std::string pivot(const std::vector<Row>& rows, Keep keep, Column column, Cell cell, const std::string& corner) {
    std::vector<std::string> cols;
    for (const Row& r : rows)
        if (keep(r) && std::find(cols.begin(), cols.end(), column(r)) == cols.end()) cols.push_back(column(r));
    if (cols.empty()) return "";
    std::vector<std::string> header{corner};
    header.insert(header.end(), cols.begin(), cols.end());
    std::vector<std::vector<std::string>> body;
    for (const std::string& m : methods_of(rows, keep)) {
        std::vector<std::string> line{m};
        for (const std::string& c : cols) {
            std::string v = "–";
            for (const Row& r : rows)
                if (keep(r) && r.method.name == m && column(r) == c) v = cell(r);
            line.push_back(v);
        }
        body.push_back(line);
    }
    return table(header, body);
}

std::string time_and_error(const Row& r) {
    return ms(cost_ms(r)) + " / " + num(r.error.rmse, 4);
}

nlohmann::json stats_json(const profile::Stats& s) {
    return {{"count", s.count}, {"min", s.min}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"mean", s.mean}};
}

} // namespace

void write_csv(const std::string& path, const std::vector<Row>& rows) {
    std::ostringstream o;
    o << "slice,scene,method,family,params,resolved,map_size,map_w,map_h,radius_texels,radius_achieved,elevation,"
         "azimuth,shape,sun_radius_deg,key_height_m,frames,gpu_ms_median,gpu_ms_p95,gpu_ms_min,sun_ms_median,"
         "total_ms_median,total_ms_p95,wall_ms_median,kernel_wall_ms,kernel_wall_p95,rmse,p99_abs,bias,max_abs,ref_"
         "noise\n";
    o.precision(6);
    for (const Row& r : rows) {
        const Setting& s = r.setting;
        o << s.slice << ',' << scene_name(s.scene) << ',' << r.method.name << ',' << r.method.family << ','
          << r.method.params << ',' << r.m.resolved << ',' << s.map_size << ',' << r.m.ls.width << ',' << r.m.ls.height
          << ',' << s.radius_texels << ',' << r.radius_texels << ',' << s.elevation_deg << ',' << s.azimuth_deg << ','
          << shape_name(s.shape) << ',' << r.sun_radius_deg << ',' << r.key_height << ',' << r.m.frames << ','
          << r.m.kernel.median << ',' << r.m.kernel.p95 << ',' << r.m.kernel.min << ',' << r.m.sun.median << ','
          << r.m.total.median << ',' << r.m.total.p95 << ',' << r.m.wall.median << ',' << r.m.kernel_wall_ms << ','
          << r.m.kernel_wall_p95 << ',' << r.error.rmse << ',' << r.error.p99_abs << ',' << r.error.bias << ','
          << r.error.max_abs << ',' << r.ref_noise << '\n';
    }
    write_file(path, o.str());
}

void write_json(const std::string& path, const Report& rep) {
    nlohmann::json j;
    j["device"] = rep.device;
    j["date"] = rep.date;
    j["mode"] = rep.mode;
    j["machine"] = rep.machine;
    j["load_average"] = {{"before", rep.load_before}, {"after", rep.load_after}};
    j["validation"] = {
        {"mode", rep.validation}, {"errors", rep.validation_errors}, {"warnings", rep.validation_warnings}};
    j["seconds"] = rep.seconds;
    j["bandwidth"] = {{"bytes", rep.bandwidth.bytes},
                      {"copy_ms", stats_json(rep.bandwidth.copy_ms)},
                      {"fill_ms", stats_json(rep.bandwidth.fill_ms)},
                      {"copy_gbps", rep.bandwidth.copy_gbps},
                      {"fill_gbps", rep.bandwidth.fill_gbps}};
    nlohmann::json targets = nlohmann::json::array();
    for (const Target& t : evaluate_targets(rep))
        targets.push_back({{"name", t.name},
                           {"measured", t.measured},
                           {"goal", t.goal},
                           {"holds", t.holds},
                           {"evaluated", t.evaluated}});
    j["targets"] = targets;
    nlohmann::json frame = {{"view", {rep.frame.setting.view_width, rep.frame.setting.view_height}},
                            {"sun_map", {rep.frame.map_w, rep.frame.map_h}},
                            {"method", rep.frame.method},
                            {"frames", rep.frame.frames},
                            {"total_ms", stats_json(rep.frame.total)},
                            {"wall_ms", stats_json(rep.frame.wall)}};
    for (const auto& [name, s] : rep.frame.passes)
        frame["passes"][name] = stats_json(s);
    j["whole_frame"] = frame;
    j["skip_rules"] = skip_json(rep.skip);
    j["view_rows"] = view_json(rep.view);
    j["view_passes"] = view_passes_json(rep.view_passes);
    j["view_pareto"] = pareto_json(rep.pareto);
    j["forest_rows"] = forest_json(rep.forest);
    j["walk_rows"] = walk_json(rep.walk);
    j["pareto_counts"] = pareto_counts(rep.rows);
    nlohmann::json rows = nlohmann::json::array();
    const std::vector<bool> front = on_pareto_front(rep.rows);
    for (size_t i = 0; i < rep.rows.size(); ++i) {
        const Row& r = rep.rows[i];
        nlohmann::json row = {{"setting", r.setting.key()},
                              {"slice", r.setting.slice},
                              {"scene", scene_name(r.setting.scene)},
                              {"method", r.method.name},
                              {"family", r.method.family},
                              {"params", r.method.params},
                              {"resolved", r.m.resolved},
                              {"map_size", r.setting.map_size},
                              {"map", {r.m.ls.width, r.m.ls.height}},
                              {"radius_texels", r.setting.radius_texels},
                              {"elevation", r.setting.elevation_deg},
                              {"shape", shape_name(r.setting.shape)},
                              {"frames", r.m.frames},
                              {"kernel_ms", stats_json(r.m.kernel)},
                              {"total_ms", stats_json(r.m.total)},
                              {"wall_ms", stats_json(r.m.wall)},
                              {"kernel_wall_ms", r.m.kernel_wall_ms},
                              {"rmse", r.error.rmse},
                              {"p99_abs", r.error.p99_abs},
                              {"bias", r.error.bias},
                              {"ref_noise", r.ref_noise},
                              {"pareto", bool(front[i])}};
        for (const auto& [name, s] : r.m.passes)
            row["passes"][name] = stats_json(s);
        rows.push_back(row);
    }
    j["rows"] = rows;
    j["notes"] = rep.notes;
    write_file(path, j.dump(1));
}

void write_markdown(const std::string& path, const Report& rep, const std::string& plots) {
    const std::vector<Row>& rows = rep.rows;
    std::ostringstream o;
    o << "### Run of " << rep.date << " (" << rep.mode << ")\n\n"
      << "- device: " << rep.device << "; machine: " << rep.machine << "\n"
      << "- load average before / after: " << rep.load_before << " / " << rep.load_after
      << " (the 2 cores were shared with other work when it is well above 0)\n"
      << "- validation: " << rep.validation << " (" << rep.validation_errors << " errors, " << rep.validation_warnings
      << " warnings); medians (and p95 in bench.csv) over the timed frames after warm-up\n"
      << "- kernel ms = a method's kernel passes (SAT passes included; PCSS needs none) by the CPU clock: median "
         "frame time (submit to fence) minus that of the same frame without kernel passes. The per-pass GPU "
         "timestamps (bench.csv gpu_ms_*, bench.json passes) miss the sat kernel's dispatch on lavapipe, see "
         "BENCHMARKS.md. RMSE, p99 |error| and bias against the Embree reference on the ground map\n"
      << "- wall time " << num(rep.seconds / 60.0, 1) << " min\n\n";

    o << "#### Targets (ratios within this run)\n\n";
    std::vector<std::vector<std::string>> tb;
    for (const Target& t : evaluate_targets(rep))
        tb.push_back({t.name, t.evaluated ? t.measured : "not in this run", t.goal,
                      !t.evaluated ? "–"
                      : t.holds    ? "holds"
                                   : "**misses**"});
    o << table({"target", "measured", "goal", ""}, tb);

    auto slice = [](const char* name, SceneKind scene) {
        return [=](const Row& r) { return r.setting.slice == name && r.setting.scene == scene; };
    };
    auto radius_col = [](const Row& r) { return "r=" + num(r.setting.radius_texels, 0); };
    using enum SceneKind;
    for (SceneKind scene : {RandomPlate, Pinhole}) {
        const std::string t = pivot(rows, slice("radius", scene), radius_col, time_and_error, "kernel ms / RMSE");
        if (t.empty()) continue;
        o << "#### Kernel radius (" << scene_name(scene) << ", 1024² in full runs, disk, e = 90°)\n\n" << t;
    }
    const std::string size = pivot(
        rows, slice("size", RandomPlate), [](const Row& r) { return std::to_string(r.setting.map_size) + "²"; },
        time_and_error, "kernel ms / RMSE");
    if (!size.empty()) o << "#### Sun-map size (random_plate, r = 16 in full runs, disk, e = 90°)\n\n" << size;

    // The thesis's table 4.2 beside ours.
    {
        struct Col {
            uint32_t size;
            double e;
            double thesis_ms;
            int thesis_rows;
        };
        const std::vector<Col> thesis{{512, 15, 480, 132},   {1024, 15, 2052, 264}, {512, 30, 984, 256},
                                      {1024, 30, 4066, 512}, {512, 45, 1422, 362},  {1024, 45, 5844, 724},
                                      {512, 60, 1740, 443},  {1024, 60, 7119, 886}, {512, 90, 2037, 512},
                                      {1024, 90, 8250, 1024}};
        std::vector<Col> cols;
        for (const Col& c : thesis)
            for (const Row& r : rows)
                if (r.setting.slice == "thesis" && r.setting.map_size == c.size && r.setting.elevation_deg == c.e) {
                    cols.push_back(c);
                    break;
                }
        if (cols.empty()) { // quick runs: whatever the thesis slice holds, without the thesis's numbers
            std::set<std::pair<uint32_t, double>> seen;
            for (const Row& r : rows)
                if (r.setting.slice == "thesis" && seen.insert({r.setting.map_size, r.setting.elevation_deg}).second)
                    cols.push_back({r.setting.map_size, r.setting.elevation_deg, 0, 0});
        }
        if (!cols.empty()) {
            std::vector<std::string> header{
                "",
            };
            for (const Col& c : cols)
                header.push_back(num(c.e, 0) + "° " + std::to_string(c.size));
            std::vector<std::vector<std::string>> body;
            std::vector<std::string> dims{"thesis map (px)"}, thesis_ms{"thesis, brute 16×16 sun, 9800 GTX (ms)"},
                ours_dims{"our map (texels)"};
            for (const Col& c : cols) {
                dims.push_back(c.thesis_rows ? std::to_string(c.size) + "×" + std::to_string(c.thesis_rows) : "–");
                thesis_ms.push_back(c.thesis_ms > 0 ? num(c.thesis_ms, 0) : "–");
                std::string d = "–";
                for (const Row& r : rows)
                    if (r.setting.slice == "thesis" && r.setting.map_size == c.size && r.setting.elevation_deg == c.e)
                        d = std::to_string(r.m.ls.width) + "×" + std::to_string(r.m.ls.height);
                ours_dims.push_back(d);
            }
            body.push_back(dims);
            body.push_back(thesis_ms);
            body.push_back(ours_dims);
            for (const std::string& m : methods_of(rows, [](const Row& r) { return r.setting.slice == "thesis"; })) {
                std::vector<std::string> line{m + " (kernel ms / RMSE)"};
                for (const Col& c : cols) {
                    std::string v = "–";
                    for (const Row& r : rows)
                        if (r.setting.slice == "thesis" && r.method.name == m && r.setting.map_size == c.size &&
                            r.setting.elevation_deg == c.e)
                            v = time_and_error(r);
                    line.push_back(v);
                }
                body.push_back(line);
            }
            o << "#### The thesis's table 4.2 beside ours (procedural maple, r = 8 texels at mid-crown, disk)\n\n"
              << table(header, body);
        }
    }

    const std::string shapes = pivot(
        rows, slice("shape", Pinhole), [](const Row& r) { return std::string(shape_name(r.setting.shape)); },
        time_and_error, "kernel ms / RMSE");
    if (!shapes.empty()) o << "#### Sun shape (pinhole_plate, r = 16 in full runs, e = 60°)\n\n" << shapes;
    const std::string stacked = pivot(
        rows, slice("stacked", Stacked), [](const Row& r) { return "e=" + num(r.setting.elevation_deg, 0) + "°"; },
        [](const Row& r) { return time_and_error(r) + " / " + num(r.error.bias, 4); }, "kernel ms / RMSE / bias");
    if (!stacked.empty()) o << "#### Two stacked plates (r and 2r; r = 8 in full runs)\n\n" << stacked;

    // Closeness to the machine's limit.
    if (rep.bandwidth.copy_gbps > 0) {
        o << "#### Closeness to the machine's limit\n\n"
          << "Copy bandwidth measured in this run: vkCmdCopyBuffer of " << rep.bandwidth.bytes / (1 << 20)
          << " MiB, median " << ms(rep.bandwidth.copy_ms.median) << " ms = " << num(rep.bandwidth.copy_gbps, 1)
          << " GB/s read + written (fill: " << num(rep.bandwidth.fill_gbps, 1)
          << " GB/s). Bound = the bytes a pass must read and write at least (every input texel once, every output "
             "once) / that bandwidth; multiple = median time / bound.\n\n";
        const Row* largest = nullptr;
        for (const Row& r : rows)
            if (r.setting.slice == "size" && (!largest || r.setting.map_size > largest->setting.map_size)) largest = &r;
        std::vector<std::vector<std::string>> body;
        for (const Row& r : rows) {
            if (!largest || r.setting.key() != largest->setting.key()) continue;
            double bytes = 0, stamped = 0;
            std::string passes;
            for (const auto& [pass, s] : r.m.passes) {
                if (pass.rfind("kernel.", 0) != 0) continue;
                bytes += pass_bytes(pass, r.m.ls, 0);
                stamped += s.median;
                const double b = bound_ms(pass_bytes(pass, r.m.ls, 0), rep.bandwidth);
                if (b > 0) passes += (passes.empty() ? "" : ", ") + pass.substr(7) + " " + num(s.median / b, 1) + "×";
            }
            const double bound = bound_ms(bytes, rep.bandwidth);
            body.push_back({r.method.name, num(bytes / (1 << 20), 0), ms(bound), ms(cost_ms(r)),
                            num(cost_ms(r) / bound, 1) + "×", passes});
        }
        if (largest) {
            const Row& r = *largest;
            const double sun_bound = bound_ms(pass_bytes("sun", r.m.ls, 0), rep.bandwidth);
            o << "At " << r.m.ls.width << "×" << r.m.ls.height << " (size slice). The sun pass: " << ms(r.m.sun.median)
              << " ms against a " << ms(sun_bound) << " ms bound (" << num(r.m.sun.median / sun_bound, 1) << "×).\n\n"
              << table({"method", "MiB moved", "bound ms", "kernel ms", "multiple", "per pass, by timestamps"}, body);
        }
    }

    if (rep.frame.frames > 0) {
        const FrameResult& f = rep.frame;
        std::vector<std::vector<std::string>> body;
        for (const auto& [name, s] : f.passes)
            body.push_back({name, ms(s.median), ms(s.p95)});
        body.push_back({"sum of the timestamps", ms(f.total.median), ms(f.total.p95)});
        body.push_back({"**frame, CPU clock**", ms(f.wall.median), ms(f.wall.p95)});
        o << "#### Whole frame: sample garden, " << f.setting.view_width << "×" << f.setting.view_height << ", sun map "
          << f.map_w << "×" << f.map_h << ", auto → " << f.method << ", " << f.frames << " frames\n\n"
          << table({"pass (timestamps)", "median ms", "p95 ms"}, body) << "= " << num(1000.0 / f.wall.median, 1)
          << " frames per second (goal 30). The frame's CPU-clock time minus the timestamps is mostly the sat "
             "kernel's dispatch, which lavapipe's timestamps miss.\n\n";
    }

    o << skip_markdown(rep.skip);
    o << view_markdown(rep.view);
    o << view_passes_markdown(rep.view_passes);
    o << pareto_markdown(rep.pareto);

    {
        std::vector<std::vector<std::string>> body;
        for (const auto& [m, n] : pareto_counts(rows))
            body.push_back({m, std::to_string(n)});
        o << "#### Pareto fronts (kernel time vs RMSE, per setting)\n\n"
          << table({"method", "settings on the front"}, body);
    }

    o << "#### Plots\n\n"
      << "![time vs RMSE](" << plots << "time_vs_rmse.png) ![time vs pixels](" << plots
      << "time_vs_pixels.png) ![time vs radius](" << plots << "time_vs_radius.png)";
    if (!rep.pareto.empty()) o << " ![the view's time vs RMSE](" << plots << "view_pareto.png)";
    o << "\n\n";
    if (!rep.notes.empty()) {
        o << "#### Notes\n\n";
        for (const std::string& n : rep.notes)
            o << "- " << n << "\n";
        o << "\n";
    }
    write_file(path, o.str());
}

} // namespace kmr::bench
