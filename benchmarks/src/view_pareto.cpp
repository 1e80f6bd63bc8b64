#include "view_pareto.hpp"

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kmr::bench {

namespace {

constexpr double kElevation = 60, kAzimuth = 180;
/// Every kStride-th pixel of every kStride-th row is compared (the receiver tests' spacing).
constexpr uint32_t kStride = 5;
constexpr double kNear = 2.0, kFar = 12.0; ///< metres from the eye the receivers lie within

using Select = std::function<bool(const glm::dvec3& p, double distance)>;

struct Receivers {
    std::string name;
    Select select;
};

struct ParetoScene {
    std::string name;
    scene::Scene scene;
    Camera camera;
    std::vector<Receivers> receivers;
};

struct Setting {
    std::string name;
    KernelMethod method = KernelMethod::Auto;
    int pcf_taps = 32, rank = 0, layers = 4;
};

bool on_ground(const glm::dvec3& p) {
    return std::abs(p.y) < 2e-3;
}
Receivers ground_ahead() {
    return {"ground 2-12 m", [](const glm::dvec3& p, double d) { return on_ground(p) && d >= kNear && d <= kFar; }};
}
Receivers off_ground_ahead() {
    return {"off the ground, within 12 m", [](const glm::dvec3& p, double d) { return !on_ground(p) && d <= kFar; }};
}

/// The garden's kind of tree with furniture: a maple, a table top 0.76 m high in its shade
/// and a crate (the receiver tests' scene), seen at eye level from south-east of the trunk.
ParetoScene maple_with_table() {
    ParetoScene s;
    s.name = "maple, table and crate";
    s.scene = scene::procedural_tree(scene::tree_preset("maple"), 1);
    s.scene.append(scene::ground_plane(20));
    s.scene.append(scene::box({-0.5, 0.74, -1.5}, {0.6, 0.02, 0.4}, "table_top"));
    s.scene.append(scene::box({1.0, 0.5, -1.0}, {0.3, 0.5, 0.3}, "crate"));
    s.camera.position = {1.5, 1.6, 1.0};
    s.camera.target = {-1.0, 0.0, -2.5};
    s.camera.vertical_fov_deg = 60;
    const glm::dvec3 L = sun::make_sun_frame(kElevation, kAzimuth).L;
    s.receivers = {ground_ahead(),
                   {"table top", [](const glm::dvec3& p, double) { return std::abs(p.y - 0.76) < 2e-3 && p.x < 0.2; }},
                   // The side facing the sun (n.L > 0.3): at the terminator V flips with the depth buffer's normal.
                   {"trunk's sunny side", [L](const glm::dvec3& p, double) {
                        const glm::dvec3 n = glm::normalize(glm::dvec3(p.x, 0.0, p.z));
                        return std::hypot(p.x, p.z) < 0.22 && p.y > 0.05 && p.y < 2.5 && glm::dot(n, L) > 0.3;
                    }}};
    return s;
}

/// A scene seen as the samples see it: eye level in its densest crown's shade.
ParetoScene close_up(const std::string& name, scene::Scene scene) {
    ParetoScene s;
    s.name = name;
    s.scene = std::move(scene);
    s.camera = samples::close_up_camera(samples::canopy_view(s.scene, sun::make_sun_frame(kElevation, kAzimuth)));
    s.receivers = {ground_ahead(), off_ground_ahead()};
    return s;
}

std::vector<Setting> settings(bool quick) {
    if (quick)
        return {{"hard", KernelMethod::Hard},
                {"pcss 32", KernelMethod::Pcss},
                {"sat", KernelMethod::Sat},
                {"auto", KernelMethod::Auto}};
    std::vector<Setting> out{{"hard", KernelMethod::Hard}};
    for (int taps : {16, 32, 64})
        out.push_back({"pcss " + std::to_string(taps), KernelMethod::Pcss, taps});
    out.push_back({"sat", KernelMethod::Sat});
    for (int rank : {1, 2, 4})
        out.push_back({"separable " + std::to_string(rank), KernelMethod::Separable, 32, rank});
    for (int layers : {2, 4, 8})
        out.push_back({"layered " + std::to_string(layers), KernelMethod::Layered, 32, 0, layers});
    out.push_back({"auto", KernelMethod::Auto});
    return out;
}

/// The reference's two estimates (seeds 1 and 2) at each compared pixel: their mean is the
/// truth, their difference measures its sampling noise.
struct Truth {
    std::map<size_t, std::pair<double, double>> at;
};

Truth reference_at(const ParetoScene& s, const HeadlessResult& res) {
    const sun::SunFrame sun = sun::make_sun_frame(kElevation, kAzimuth);
    const reference::ReferenceScene ref(s.scene);
    reference::Options a, b;
    a.samples = b.samples = 256;
    b.seed = 2;
    Truth t;
    const uint32_t w = res.view_visibility.width;
    for (size_t i = 0; i < res.view_visibility.values.size(); ++i) {
        if ((i % w) % kStride != 0 || (i / w) % kStride != 0) continue;
        const float* xyza = &res.view_positions[4 * i];
        if (xyza[3] < 0.5f) continue;
        const glm::dvec3 p(xyza[0], xyza[1], xyza[2]);
        const double distance = glm::length(p - s.camera.position);
        bool wanted = false;
        for (const Receivers& r : s.receivers)
            wanted = wanted || r.select(p, distance);
        if (!wanted) continue;
        const glm::dvec3 from = p + 2e-3 * sun.L; // off the receiver's own surface
        t.at[i] = {ref.visibility(from, sun::Shape::disk(), sun, a, i),
                   ref.visibility(from, sun::Shape::disk(), sun, b, i)};
    }
    return t;
}

/// `classes` and one more: every pixel any of them takes (the scene's receivers together:
/// what "auto on the front of a scene" is judged on).
std::vector<Receivers> with_every_receiver(const std::vector<Receivers>& classes) {
    std::vector<Receivers> out = classes;
    out.push_back({"every receiver above", [classes](const glm::dvec3& p, double d) {
                       return std::any_of(classes.begin(), classes.end(),
                                          [&](const Receivers& r) { return r.select(p, d); });
                   }});
    return out;
}

void mark_front(std::vector<ParetoRow>& rows) {
    for (ParetoRow& r : rows) {
        r.on_front = true;
        for (const ParetoRow& q : rows)
            if (&q != &r && q.scene == r.scene && q.receivers == r.receivers && q.wall.median < r.wall.median &&
                q.rmse < r.rmse)
                r.on_front = false;
    }
}

} // namespace

std::vector<ParetoRow> run_view_pareto(const vk::Context& ctx, int frames, bool quick, bool level_cache) {
    std::vector<ParetoScene> scenes;
    scenes.push_back(maple_with_table());
    if (!quick) {
        scenes.push_back(close_up("forest (150 m)", scene::builtin_scene("forest")));
        scene::Scene oak = scene::procedural_tree(scene::tree_preset("oak_cards"), 1);
        oak.append(scene::ground_plane(20));
        scenes.push_back(close_up("card-built oak", std::move(oak)));
    }
    const uint32_t width = quick ? 320 : 1280, height = quick ? 180 : 720;
    std::vector<ParetoRow> rows;
    for (const ParetoScene& s : scenes) {
        HeadlessRenderer renderer(ctx, s.scene, sun::Shape::disk(),
                                  {std::round(s.camera.position.x), 0.0, std::round(s.camera.position.z)});
        Truth truth;
        for (const Setting& setting : settings(quick)) {
            std::printf("pareto: %s, %s\n", s.name.c_str(), setting.name.c_str());
            std::fflush(stdout);
            HeadlessRequest r;
            r.settings.sun_elevation_deg = kElevation;
            r.settings.sun_azimuth_deg = kAzimuth;
            r.settings.method = setting.method;
            r.settings.pcss.pcf_taps = setting.pcf_taps;
            r.settings.separable.rank = setting.rank;
            r.settings.layers = setting.layers;
            r.view_width = width;
            r.view_height = height;
            r.view_visibility = true;
            r.camera = s.camera;
            r.reuse_unchanged = level_cache; // off: every frame computes its levels, as a frame with wind does
            renderer.run(r);                 // warm-up: pipelines, tables
            r.frames = uint32_t(frames);
            const HeadlessResult res = renderer.run(r);
            if (truth.at.empty()) truth = reference_at(s, res); // the depth, and so the pixels, is every method's
            std::string level0 = "none";
            if (!res.view.levels.empty() && res.view.levels.front().active) {
                const DappledFrame& f = res.view.levels.front();
                level0 = std::string(kernel_method_name(f.method)) + "; off the ground: " + f.off_ground.name;
            }
            for (const Receivers& receivers : with_every_receiver(s.receivers)) {
                ParetoRow row{s.name, receivers.name, setting.name, level0, res.profile.cpu()};
                double err2 = 0, split2 = 0, bias = 0;
                for (const auto& [i, ab] : truth.at) {
                    const float* xyza = &res.view_positions[4 * i];
                    const glm::dvec3 p(xyza[0], xyza[1], xyza[2]);
                    if (!receivers.select(p, glm::length(p - s.camera.position))) continue;
                    const double d = res.view_visibility.values[i] - 0.5 * (ab.first + ab.second);
                    err2 += d * d;
                    bias += d;
                    split2 += (ab.first - ab.second) * (ab.first - ab.second);
                    ++row.pixels;
                }
                if (!row.pixels) continue;
                const double n = double(row.pixels);
                // Var(a - b) = 2 sigma^2; the truth, their mean, has sigma^2 / 2 of noise.
                row.rmse = std::sqrt(std::max(0.0, err2 / n - split2 / n / 4.0));
                row.bias = bias / n;
                rows.push_back(row);
            }
        }
    }
    mark_front(rows);
    return rows;
}

void write_pareto_csv(const std::string& path, const std::vector<ParetoRow>& rows) {
    std::ofstream out(path);
    out << "scene,receivers,method,level0,frame_ms_median,frame_ms_p95,rmse,bias,pixels,on_front\n";
    for (const ParetoRow& r : rows)
        out << '"' << r.scene << "\",\"" << r.receivers << "\"," << r.method << ",\"" << r.level0 << "\","
            << r.wall.median << "," << r.wall.p95 << "," << r.rmse << "," << r.bias << "," << r.pixels << ","
            << (r.on_front ? 1 : 0) << "\n";
}

nlohmann::json pareto_json(const std::vector<ParetoRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const ParetoRow& r : rows)
        a.push_back({{"scene", r.scene},
                     {"receivers", r.receivers},
                     {"method", r.method},
                     {"level0", r.level0},
                     {"frame_ms_median", r.wall.median},
                     {"frame_ms_p95", r.wall.p95},
                     {"rmse", r.rmse},
                     {"bias", r.bias},
                     {"pixels", r.pixels},
                     {"on_front", r.on_front}});
    return a;
}

std::string pareto_markdown(const std::vector<ParetoRow>& rows) {
    if (rows.empty()) return "";
    std::ostringstream o;
    o << "#### The view's run time against its error (1280×720, eye level in a crown's shade, sun 60° S; frame ms "
         "by the CPU clock, median of "
      << rows.front().wall.count
      << " frames, every level computed; V against Embree at every 5th pixel of every 5th row, its noise "
         "taken out)\n\n";
    std::vector<std::pair<std::string, std::string>> groups;
    for (const ParetoRow& r : rows)
        if (std::find(groups.begin(), groups.end(), std::pair{r.scene, r.receivers}) == groups.end())
            groups.push_back({r.scene, r.receivers});
    for (const auto& [scene, receivers] : groups) {
        std::vector<ParetoRow> g;
        for (const ParetoRow& r : rows)
            if (r.scene == scene && r.receivers == receivers) g.push_back(r);
        std::sort(g.begin(), g.end(),
                  [](const ParetoRow& a, const ParetoRow& b) { return a.wall.median < b.wall.median; });
        o << "**" << scene << ", " << receivers << "** (" << g.front().pixels << " pixels)\n\n"
          << "| setting | frame ms | RMSE | bias | on the front | level 0 |\n|---|---:|---:|---:|---|---|\n";
        for (const ParetoRow& r : g) {
            char line[512];
            std::snprintf(line, sizeof line, "| %s | %.0f | %.4f | %+.4f | %s | %s |\n", r.method.c_str(),
                          r.wall.median, r.rmse, r.bias, r.on_front ? "yes" : "", r.level0.c_str());
            o << line;
        }
        const auto automatic = std::find_if(g.begin(), g.end(), [](const ParetoRow& r) { return r.method == "auto"; });
        if (automatic != g.end() && !automatic->on_front) {
            o << "\nauto is not on the front here: ";
            for (const ParetoRow& q : g)
                if (q.wall.median < automatic->wall.median && q.rmse < automatic->rmse)
                    o << q.method << " (" << std::lround(q.wall.median) << " ms, " << q.rmse << ") ";
            o << "is faster and more accurate.\n";
        }
        o << "\n";
    }
    return o.str();
}

} // namespace kmr::bench
