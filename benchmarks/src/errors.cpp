#include "errors.hpp"

#include "komorebi/reference/reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace kmr::bench {

ErrorStats compare(const std::vector<float>& v, const std::vector<float>& ref) {
    ErrorStats e;
    if (v.empty() || v.size() != ref.size()) return e;
    std::vector<double> abs_err(v.size());
    double sq = 0, sum = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const double d = double(v[i]) - double(ref[i]);
        sq += d * d;
        sum += d;
        abs_err[i] = std::abs(d);
    }
    e.rmse = std::sqrt(sq / double(v.size()));
    e.bias = sum / double(v.size());
    std::sort(abs_err.begin(), abs_err.end());
    e.p99_abs = abs_err[std::min(abs_err.size() - 1, size_t(std::ceil(0.99 * double(abs_err.size()))) - 1)];
    e.max_abs = abs_err.back();
    return e;
}

namespace {

/// FNV-1a: a file name for a cache key that is the same on every run.
uint64_t fnv1a(const std::string& s) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s)
        h = (h ^ c) * 1099511628211ull;
    return h;
}

bool read_floats(const std::string& path, std::vector<float>& out, double& noise, size_t count) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.resize(count);
    in.read(reinterpret_cast<char*>(&noise), sizeof noise);
    in.read(reinterpret_cast<char*>(out.data()), std::streamsize(count * sizeof(float)));
    return bool(in);
}

void write_floats(const std::string& path, const std::vector<float>& v, double noise) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(&noise), sizeof noise);
    out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(float)));
}

} // namespace

ReferenceCache::ReferenceCache(std::string dir, int samples) : dir_(std::move(dir)), samples_(samples) {
    if (!dir_.empty()) std::filesystem::create_directories(dir_);
}

const ReferenceMap& ReferenceCache::get(const std::string& key, const Stage& st, const Setting& s, int px) {
    // The key names the setting; the cache file also depends on what makes the map.
    // The geometry's fingerprint too, so a changed scene never reads a stale map.
    uint64_t geometry = 1469598103934665603ull;
    const auto fold = [&](float c) {
        uint32_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        geometry = (geometry ^ bits) * 1099511628211ull;
    };
    for (const scene::Mesh& m : st.scene.meshes) {
        for (const glm::vec3& p : m.positions)
            for (float c : {p.x, p.y, p.z})
                fold(c);
        for (const scene::Instance& at : m.instances)
            for (const glm::vec4& row : at.rows)
                for (int k = 0; k < 4; ++k)
                    fold(row[k]);
    }
    char full[512];
    std::snprintf(full, sizeof full, "%s|px%d|n%d|a%.9g|h%.9g|rect%.9g,%.9g,%.9g,%.9g|g%016llx", key.c_str(), px,
                  samples_, st.shape.radius_deg, st.key_height, st.error_rect.x0, st.error_rect.z0, st.error_rect.x1,
                  st.error_rect.z1, static_cast<unsigned long long>(geometry));
    auto it = maps_.find(full);
    if (it != maps_.end()) return it->second;

    ReferenceMap map;
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.ref", static_cast<unsigned long long>(fnv1a(full)));
    const std::string path = dir_.empty() ? std::string() : dir_ + "/" + name;
    if (path.empty() || !read_floats(path, map.values, map.noise, size_t(px) * px)) {
        const auto start = std::chrono::steady_clock::now();
        const reference::ReferenceScene rs(st.scene);
        const sun::Shape shape = sun::Shape::create(st.shape);
        const sun::SunFrame frame = sun::make_sun_frame(s.elevation_deg, s.azimuth_deg);
        const reference::GroundRect rect{
            st.error_rect.x0, st.error_rect.z0, st.error_rect.x1, st.error_rect.z1, px, px};
        reference::Options o;
        o.samples = samples_;
        map.values = reference::ground_visibility(rs, shape, frame, rect, o);
        // The reference's own noise: var(r) = E[(r1 - r2)^2] / 2 from a second seed.
        o.seed = 2;
        const std::vector<float> second = reference::ground_visibility(rs, shape, frame, rect, o);
        double sq = 0;
        for (size_t i = 0; i < second.size(); ++i)
            sq += std::pow(double(map.values[i]) - second[i], 2);
        map.noise = std::sqrt(sq / (2.0 * double(second.size())));
        map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!path.empty()) write_floats(path, map.values, map.noise);
    }
    return maps_.emplace(full, std::move(map)).first->second;
}

} // namespace kmr::bench
