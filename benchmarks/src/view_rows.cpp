#include "view_rows.hpp"

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"
#include "scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kmr::bench {

namespace {

constexpr double kElevation = 60, kLowElevation = 15, kAzimuth = 180;
// view_visibility's taps (shaders/passes/view_visibility.comp): a ground pixel reads its level's V
// bilinearly (4 texels); any other pixel runs level 0's blocker search (sums and nearest
// depths: 2 reads a tap) and filter taps of two 4-texel gathers (OffGroundKernel: 16 and 64
// unless hard or pcss), or, in a level 0 with height slabs, per slab above it 16 search reads
// and 64 taps of up to 5 reads (counted for every slab: an upper bound, as taps stop at the
// first opaque slab). Pixels in a blend zone read two levels; the estimate counts one.
constexpr double kGroundReads = 4, kReadsPerSlab = 16 + 64 * 5;

/// The off-ground reads of a view whose level 0 is `finest`.
double off_ground_reads(const DappledFrame& finest) {
    if (finest.active && !finest.slab_maps.empty()) return kReadsPerSlab * double(finest.slab_maps.size());
    const OffGroundKernel& k = finest.off_ground;
    return k.kernel_taps == 0 ? 8.0 : 2.0 * k.search_taps + 8.0 * k.kernel_taps;
}
constexpr double kLevelBytesPerTexel = 16 + 8 + 4;

struct ViewCase {
    std::string varies, scene_name;
    scene::Scene scene;
    uint32_t trees = 0;
    uint32_t width = 1280, height = 720;
    bool still = false;
    bool rmse = false;
    double elevation = kElevation;
};

/// A forest of `trees` at the 150 m forest's density (40 trees), so that only its extent grows.
scene::Scene forest_of(uint32_t trees) {
    scene::ForestParams p;
    p.trees = int(trees);
    p.side = float(std::max(30.0, 150.0 * std::sqrt(trees / 40.0)));
    return scene::procedural_forest(p, 1);
}

/// RMSE of the mask against Embree at every 8th pixel of every 8th row that sees the ground
/// within level 0, the reference's sampling noise removed (two seeds: their difference
/// measures it).
std::pair<double, size_t> ground_rmse(const scene::Scene& s, const HeadlessResult& res, const Camera& camera,
                                      double within, double elevation) {
    const sun::SunFrame sun = sun::make_sun_frame(elevation, kAzimuth);
    const reference::ReferenceScene ref(s);
    reference::Options a, b;
    a.samples = b.samples = 256;
    b.seed = 2;
    const uint32_t w = res.view_visibility.width;
    double err2 = 0, split2 = 0;
    size_t n = 0;
    for (size_t i = 0; i < res.view_visibility.values.size(); i += 8) {
        if ((i / w) % 8 != 0) continue;
        const float* xyza = &res.view_positions[4 * i];
        const glm::dvec3 p(xyza[0], xyza[1], xyza[2]);
        if (xyza[3] < 0.5f || std::abs(p.y) > 2e-3 || glm::length(p - camera.position) > within) continue;
        const glm::dvec3 from = p + 2e-3 * sun.L;
        const double va = ref.visibility(from, sun::Shape::disk(), sun, a, i);
        const double vb = ref.visibility(from, sun::Shape::disk(), sun, b, i);
        const double d = res.view_visibility.values[i] - 0.5 * (va + vb);
        err2 += d * d;
        split2 += (va - vb) * (va - vb);
        ++n;
    }
    if (!n) return {-1.0, 0};
    return {std::sqrt(std::max(0.0, (err2 - split2 / 4.0) / double(n))), n};
}

ViewRow run_case(const vk::Context& ctx, const ViewCase& c, int frames, bool level_cache) {
    std::printf("view: %s, %s, %ux%u%s\n", c.varies.c_str(), c.scene_name.c_str(), c.width, c.height,
                c.still ? ", still" : "");
    std::fflush(stdout);
    const sun::SunFrame sun = sun::make_sun_frame(c.elevation, kAzimuth);
    HeadlessRequest r;
    r.settings.sun_elevation_deg = c.elevation;
    r.settings.sun_azimuth_deg = kAzimuth;
    r.view_width = c.width;
    r.view_height = c.height;
    r.view_visibility = true; // positions: which pixels are off the ground
    r.camera = samples::close_up_camera(samples::canopy_view(c.scene, sun));
    r.reuse_unchanged = c.still || level_cache;
    HeadlessRenderer renderer(ctx, c.scene, sun::Shape::disk(),
                              {std::round(r.camera.position.x), 0.0, std::round(r.camera.position.z)});
    renderer.run(r); // warm-up; for a still row, the frame whose levels the timed ones keep
    r.frames = uint32_t(frames);
    const HeadlessResult res = renderer.run(r);

    ViewRow row;
    row.varies = c.varies;
    row.scene = c.scene_name;
    row.trees = c.trees;
    row.view_w = c.width;
    row.view_h = c.height;
    row.still = c.still;
    row.wall = res.profile.cpu();
    row.levels_reused = res.view.levels_reused;
    row.transient_mib = double(res.transient_bytes) / (1 << 20);
    for (const DappledFrame& f : res.view.levels) {
        char text[96] = "skipped";
        if (f.active) std::snprintf(text, sizeof text, "%.0f mm %ux%u", 1000.0 * f.ls.texel, f.ls.width, f.ls.height);
        row.levels += (row.levels.empty() ? "" : ", ") + std::string(text);
        // A kept level draws no caster (LevelReuse): count the texels this frame computed.
        if (f.active && f.casters_drawn > 0) row.level_mtexels += double(f.ls.width) * f.ls.height / 1e6;
    }
    if (!res.view.levels.empty())
        row.method = res.view.levels.front().active ? kernel_method_name(res.view.levels.front().method) : "none";
    row.level_mib = row.level_mtexels * 1e6 * kLevelBytesPerTexel / (1 << 20);
    size_t surface = 0, off_ground = 0;
    for (size_t i = 0; i < res.view_visibility.values.size(); ++i) {
        if (res.view_positions[4 * i + 3] < 0.5f) continue;
        ++surface;
        off_ground += std::abs(res.view_positions[4 * i + 1]) > 2e-3f ? 1 : 0;
    }
    row.off_ground_share = surface ? double(off_ground) / double(surface) : 0.0;
    const double off_reads = res.view.levels.empty() ? 0.0 : off_ground_reads(res.view.levels.front());
    row.reads_per_pixel = (1.0 - row.off_ground_share) * kGroundReads + row.off_ground_share * off_reads;
    if (c.rmse) {
        const CascadeOptions levels;
        std::tie(row.rmse, row.rmse_pixels) = ground_rmse(c.scene, res, r.camera, levels.first_distance, c.elevation);
    }
    return row;
}

} // namespace

std::vector<ViewRow> run_view_rows(const vk::Context& ctx, int frames, bool quick, bool level_cache) {
    std::vector<ViewRow> rows;
    const scene::Scene garden = scene::sample_garden();
    if (quick) {
        rows.push_back(run_case(ctx, {"scene", "sample garden", garden, 3, 320, 180}, frames, level_cache));
        rows.push_back(run_case(ctx, {"reuse", "sample garden", garden, 3, 320, 180, true}, frames, level_cache));
        return rows;
    }
    const scene::Scene glade = scene::procedural_glade(1);
    rows.push_back(run_case(ctx, {"scene", "sample garden", garden, 3}, frames, level_cache));
    rows.push_back(run_case(ctx, {"scene", "glade (two dense trees, ground mesh)", glade, 2, 1280, 720, false, true},
                            frames, level_cache));
    rows.push_back(run_case(ctx, {"scene", "forest (150 m, ground mesh)", scene::builtin_scene("forest"), 40}, frames,
                            level_cache));
    rows.push_back(run_case(ctx, {"reuse", "sample garden", garden, 3, 1280, 720, true}, frames, level_cache));
    rows.push_back(run_case(ctx, {"sun", "sample garden, sun 15°", garden, 3, 1280, 720, false, false, kLowElevation},
                            frames, level_cache));
    for (const auto& [w, h] : {std::pair{640u, 360u}, {1920u, 1080u}})
        rows.push_back(run_case(ctx, {"pixels", "sample garden", garden, 3, w, h}, frames, level_cache));
    for (uint32_t trees : {1u, 10u, 40u, 160u}) {
        char name[64];
        std::snprintf(name, sizeof name, "forest of %u (%.0f m)", trees,
                      std::max(30.0, 150.0 * std::sqrt(trees / 40.0)));
        rows.push_back(run_case(ctx, {"trees", name, forest_of(trees), trees}, frames, level_cache));
    }
    return rows;
}

void write_view_csv(const std::string& path, const std::vector<ViewRow>& rows) {
    std::ofstream out(path);
    out << "varies,scene,trees,view_w,view_h,still,method,levels_reused,level_mtexels,level_mib,off_ground_share,"
           "reads_per_pixel,transient_mib,frame_ms_median,frame_ms_p95,rmse,rmse_pixels\n";
    for (const ViewRow& r : rows)
        out << r.varies << ",\"" << r.scene << "\"," << r.trees << "," << r.view_w << "," << r.view_h << ","
            << (r.still ? 1 : 0) << "," << r.method << "," << r.levels_reused << "," << r.level_mtexels << ","
            << r.level_mib << "," << r.off_ground_share << "," << r.reads_per_pixel << "," << r.transient_mib << ","
            << r.wall.median << "," << r.wall.p95 << "," << r.rmse << "," << r.rmse_pixels << "\n";
}

nlohmann::json view_json(const std::vector<ViewRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const ViewRow& r : rows)
        a.push_back({{"varies", r.varies},
                     {"scene", r.scene},
                     {"trees", r.trees},
                     {"view", {r.view_w, r.view_h}},
                     {"still", r.still},
                     {"method", r.method},
                     {"levels", r.levels},
                     {"levels_reused", r.levels_reused},
                     {"level_mtexels", r.level_mtexels},
                     {"level_mib", r.level_mib},
                     {"off_ground_share", r.off_ground_share},
                     {"reads_per_pixel", r.reads_per_pixel},
                     {"transient_mib", r.transient_mib},
                     {"frame_ms_median", r.wall.median},
                     {"frame_ms_p95", r.wall.p95},
                     {"rmse", r.rmse},
                     {"rmse_pixels", r.rmse_pixels}});
    return a;
}

std::string view_markdown(const std::vector<ViewRow>& rows) {
    if (rows.empty()) return "";
    std::ostringstream o;
    o << "#### The per-pixel view (kmr::Module, cascades, auto; eye level in a crown's shade, sun 60° S unless the row "
         "says; frame ms by "
         "the CPU clock, median of "
      << rows.front().wall.count << " frames)\n\n"
      << "| varies | scene | trees | view | levels (texel, map) | level 0 | computed texels (M) | their images MiB | "
         "off-ground pixels | reads / pixel | transient MiB | frame ms | ratio | RMSE vs Embree |\n"
      << "|---|---|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const double base = rows.front().wall.median;
    for (const ViewRow& r : rows) {
        char line[640];
        char rmse[48] = "–";
        const std::string kept = r.levels_reused ? " (" + std::to_string(r.levels_reused) + " kept)" : "";
        if (r.rmse >= 0) std::snprintf(rmse, sizeof rmse, "%.4f (%zu px)", r.rmse, r.rmse_pixels);
        std::snprintf(line, sizeof line,
                      "| %s | %s%s | %u | %u×%u | %s%s | %s | %.2f | %.0f | %.1f %% | %.0f | %.0f | %.0f | %.2f× | "
                      "%s |\n",
                      r.varies.c_str(), r.scene.c_str(), r.still ? ", still frame" : "", r.trees, r.view_w, r.view_h,
                      r.levels.c_str(), kept.c_str(), r.method.c_str(), r.level_mtexels, r.level_mib,
                      100.0 * r.off_ground_share, r.reads_per_pixel, r.transient_mib, r.wall.median,
                      base > 0 ? r.wall.median / base : 0.0, rmse);
        o << line;
    }
    o << "\nratio: against the first row. Reads / pixel estimates view_visibility's texel reads per surface pixel "
         "(ground pixels 4, others 544, or up to 336 per height slab where level 0 has them). A GPU's cost follows "
         "from the texels and bytes; lavapipe's timestamps "
         "miss compute dispatches, so the frame is timed by the clock, and the next table clocks each pass in a run "
         "of its own.\n\n";
    return o.str();
}

} // namespace kmr::bench
