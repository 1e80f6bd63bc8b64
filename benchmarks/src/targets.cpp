// The targets of issue 4 evaluated on one run's rows, and the Pareto front per setting.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace kmr::bench {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

const Row* find(const std::vector<Row>& rows, const std::string& slice, SceneKind scene, uint32_t size, double r,
                const std::string& method) {
    for (const Row& row : rows)
        if (row.setting.slice == slice && row.setting.scene == scene && row.setting.map_size == size &&
            row.setting.radius_texels == r && row.method.name == method)
            return &row;
    return nullptr;
}

} // namespace

std::vector<bool> on_pareto_front(const std::vector<Row>& rows) {
    std::vector<bool> front(rows.size(), true);
    for (size_t i = 0; i < rows.size(); ++i)
        for (size_t j = 0; j < rows.size() && front[i]; ++j) {
            const Row &a = rows[i], &b = rows[j];
            if (i == j || b.setting.key() != a.setting.key()) continue;
            const bool no_worse = cost_ms(b) <= cost_ms(a) && b.error.rmse <= a.error.rmse;
            const bool better = cost_ms(b) < cost_ms(a) || b.error.rmse < a.error.rmse;
            if (no_worse && better) front[i] = false;
        }
    return front;
}

std::map<std::string, int> pareto_counts(const std::vector<Row>& rows) {
    std::map<std::string, int> counts;
    const std::vector<bool> front = on_pareto_front(rows);
    for (size_t i = 0; i < rows.size(); ++i)
        counts[rows[i].method.name] += front[i] ? 1 : 0;
    return counts;
}

std::vector<Target> evaluate_targets(const Report& rep) {
    const std::vector<Row>& rows = rep.rows;
    std::vector<Target> out;
    using enum SceneKind;

    for (SceneKind scene : {RandomPlate, Pinhole}) {
        Target t{std::string("sat vs brute, r = 16, 1024^2, ") + scene_name(scene), "",
                 ">= 50x faster, RMSE within 0.002"};
        const Row* sat = find(rows, "radius", scene, 1024, 16, "sat");
        const Row* brute = find(rows, "radius", scene, 1024, 16, "brute");
        if (sat && brute) {
            const double speed = cost_ms(*brute) / cost_ms(*sat);
            const double d = sat->error.rmse - brute->error.rmse;
            t.measured = fmt("%.1fx (brute %.0f ms, sat %.1f ms); ", speed, cost_ms(*brute), cost_ms(*sat)) +
                         fmt("RMSE sat - brute = %+.4f (%.4f vs %.4f)", d, sat->error.rmse, brute->error.rmse);
            t.holds = speed >= 50 && std::abs(d) <= 0.002;
            t.evaluated = true;
        }
        out.push_back(t);
    }
    for (SceneKind scene : {RandomPlate, Pinhole}) {
        Target t{std::string("sat time(r = 64) / time(r = 4), 1024^2, ") + scene_name(scene), "", "<= 1.5"};
        const Row* a = find(rows, "radius", scene, 1024, 64, "sat");
        const Row* b = find(rows, "radius", scene, 1024, 4, "sat");
        if (a && b) {
            const double q = cost_ms(*a) / cost_ms(*b);
            t.measured = fmt("%.2f (%.1f / %.1f ms)", q, cost_ms(*a), cost_ms(*b));
            t.holds = q <= 1.5;
            t.evaluated = true;
        }
        out.push_back(t);
    }
    {
        Target t{"sat time(2048^2) / time(1024^2), r = 16, random_plate", "", "<= 4.5"};
        const Row* a = find(rows, "size", RandomPlate, 2048, 16, "sat");
        const Row* b = find(rows, "size", RandomPlate, 1024, 16, "sat");
        if (a && b) {
            const double q = cost_ms(*a) / cost_ms(*b);
            t.measured = fmt("%.2f (%.1f / %.1f ms)", q, cost_ms(*a), cost_ms(*b));
            t.holds = q <= 4.5;
            t.evaluated = true;
        }
        out.push_back(t);
    }
    {
        // Closeness to the machine's limit: sat's kernel passes together, at the largest size.
        Target t{"sat kernel passes vs the copy-bandwidth bound (size slice, largest map)", "", "<= 3x"};
        const Row* best = nullptr;
        for (const Row& r : rows)
            if (r.setting.slice == "size" && r.method.name == "sat" &&
                (!best || r.setting.map_size > best->setting.map_size))
                best = &r;
        if (best && rep.bandwidth.copy_gbps > 0) {
            double bytes = 0;
            for (const auto& [pass, stats] : best->m.passes)
                if (pass.rfind("kernel.", 0) == 0) bytes += pass_bytes(pass, best->m.ls, 0);
            const double multiple = cost_ms(*best) / bound_ms(bytes, rep.bandwidth);
            t.measured = fmt("%.1fx (%.1f ms against a %.1f ms bound", multiple, cost_ms(*best),
                             bound_ms(bytes, rep.bandwidth)) +
                         fmt(" at %.0f^2)", best->setting.map_size);
            t.holds = multiple <= 3.0;
            t.evaluated = true;
        }
        out.push_back(t);
    }
    {
        const FrameResult& f = rep.frame;
        Target t{fmt("whole frame %.0fx%.0f, ", f.setting.view_width, f.setting.view_height) +
                     fmt("%.0f^2 sun map, sample garden", f.setting.map_size),
                 "", "median <= 33.3 ms (30 fps)"};
        if (f.frames > 0) {
            t.measured = fmt("median %.0f ms (%.1f fps), p95 %.0f ms by the CPU clock", f.wall.median,
                             1000.0 / f.wall.median, f.wall.p95);
            t.holds = f.wall.median <= 1000.0 / 30.0;
            t.evaluated = true;
        }
        out.push_back(t);
    }
    {
        // Every method family on a Pareto front somewhere, or a reason to leave it out of auto.
        const std::vector<bool> front = on_pareto_front(rows);
        std::map<std::string, std::set<std::string>> by_family; // family -> settings where it is on the front
        for (size_t i = 0; i < rows.size(); ++i) {
            std::set<std::string>& settings = by_family[rows[i].method.family];
            if (front[i]) settings.insert(rows[i].setting.key());
        }
        Target t{"every method family on a time/RMSE Pareto front", "", "each family on at least one front"};
        t.holds = true;
        for (const auto& [family, settings] : by_family) {
            t.measured += (t.measured.empty() ? "" : ", ") + family + fmt(" %.0f", double(settings.size()));
            t.holds = t.holds && !settings.empty();
        }
        t.evaluated = !rows.empty();
        out.push_back(t);
    }
    return out;
}

} // namespace kmr::bench
