#include "casters/card_lods.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace kmr {

namespace {

/// Whether card `k` survives at `level`: a multiplicative hash of k below 2^32 / 4^level
/// (Knuth's constant spreads consecutive cards evenly; the threshold test nests the levels).
bool kept(uint32_t k, uint32_t level) {
    const uint64_t h = uint32_t(k * 2654435761u);
    return h < (uint64_t(1) << 32) >> (2 * level);
}

/// A point in the cell (x, z), hashed (stratified sampling: an unbiased estimate of a card's
/// share of the cell whatever its alignment with the grid, which the cells' centres are not).
glm::dvec2 cell_jitter(uint32_t x, uint32_t z) {
    const uint32_t h = (x * 73856093u) ^ (z * 19349663u);
    const uint32_t a = h * 2654435761u, b = (h ^ 0x9e3779b9u) * 2246822519u;
    return {double(a >> 8) / double(1u << 24), double(b >> 8) / double(1u << 24)};
}

} // namespace

std::optional<float> card_side(const scene::Mesh& mesh, const scene::Material& material) {
    if (material.alpha_mode == scene::AlphaMode::Opaque || mesh.indices.empty() || mesh.indices.size() % 6 != 0 ||
        mesh.positions.size() != mesh.indices.size() / 6 * 4)
        return std::nullopt;
    double area = 0.0;
    for (size_t c = 0; c < mesh.indices.size() / 6; ++c)
        for (size_t t = 0; t < 2; ++t) {
            const uint32_t* tri = &mesh.indices[6 * c + 3 * t];
            for (int k = 0; k < 3; ++k) // every corner among the card's own four vertices
                if (tri[k] / 4 != c) return std::nullopt;
            const glm::vec3 a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], d = mesh.positions[tri[2]];
            area += 0.5 * glm::length(glm::cross(b - a, d - a));
        }
    return float(std::sqrt(area / double(mesh.indices.size() / 6)));
}

scene::Mesh thinned_cards(const scene::Mesh& mesh, uint32_t level, float grow) {
    scene::Mesh out;
    out.name = mesh.name + "@lod" + std::to_string(level);
    out.material = mesh.material;
    out.casts = mesh.casts;
    out.receives = mesh.receives;
    for (uint32_t c = 0; c < mesh.positions.size() / 4; ++c) {
        if (!kept(c, level)) continue;
        const uint32_t first = 4 * c, base = uint32_t(out.positions.size());
        glm::vec3 centre(0.0f);
        for (uint32_t v = first; v < first + 4; ++v)
            centre += 0.25f * mesh.positions[v];
        for (uint32_t v = first; v < first + 4; ++v) {
            out.positions.push_back(centre + grow * (mesh.positions[v] - centre));
            if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[v]);
            if (!mesh.uvs.empty()) out.uvs.push_back(mesh.uvs[v]);
            if (!mesh.wind.empty()) out.wind.push_back(mesh.wind[v]);
        }
        for (size_t i = 6 * size_t(c); i < 6 * size_t(c) + 6; ++i)
            out.indices.push_back(base + mesh.indices[i] - first);
    }
    return out;
}

double covered_area(const scene::Mesh& mesh, const scene::Material& material, const scene::Texture* texture,
                    uint32_t level, float grow) {
    // Cells of an eighth of a card's side over the crown's footprint, widened by the growth,
    // at most 256 a side: a card spans up to 64 of them, and the crown's thousands of cards
    // average the share of each that its cells' sample points see (the upload calibrates
    // every card mesh's levels, a few dozen of these each, so they must stay cheap).
    const std::optional<float> side = card_side(mesh, material);
    if (!side || mesh.positions.empty()) return 0.0;
    const double reach = grow * *side;
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : mesh.positions)
        lo = glm::min(lo, glm::dvec2(p.x, p.z)), hi = glm::max(hi, glm::dvec2(p.x, p.z));
    lo -= reach, hi += reach;
    const double cell = std::max(*side / 8.0, std::max(hi.x - lo.x, hi.y - lo.y) / 256.0);
    const int nx = int(std::ceil((hi.x - lo.x) / cell)), nz = int(std::ceil((hi.y - lo.y) / cell));
    std::vector<float> transmittance(size_t(nx) * size_t(nz), 1.0f);
    const bool textured = texture && texture->width && texture->height && mesh.uvs.size() == mesh.positions.size() &&
                          texture->rgba.size() >= size_t(texture->width) * texture->height * 4;
    const float base_alpha = material.base_color_factor.a;
    auto opacity = [&](glm::vec2 uv) {
        float alpha = base_alpha;
        if (textured) { // nearest texel, repeating (glTF's default wrap)
            const float u = uv.x - std::floor(uv.x), v = uv.y - std::floor(uv.y);
            const uint32_t x = std::min(texture->width - 1, uint32_t(u * float(texture->width)));
            const uint32_t y = std::min(texture->height - 1, uint32_t(v * float(texture->height)));
            alpha *= float(texture->rgba[(size_t(y) * texture->width + x) * 4 + 3]) / 255.0f;
        }
        if (material.alpha_mode == scene::AlphaMode::Mask) return alpha >= material.alpha_cutoff ? 1.0f : 0.0f;
        return std::clamp(alpha, 0.0f, 1.0f);
    };
    // The kept cards, grown about their centres as thinned_cards grows them, seen from above.
    for (uint32_t c = 0; c < mesh.positions.size() / 4; ++c) {
        if (!kept(c, level)) continue;
        glm::dvec2 corner[4];
        glm::dvec2 centre(0.0);
        for (uint32_t v = 0; v < 4; ++v)
            corner[v] = glm::dvec2(mesh.positions[4 * c + v].x, mesh.positions[4 * c + v].z),
            centre += 0.25 * corner[v];
        for (glm::dvec2& p : corner)
            p = centre + double(grow) * (p - centre);
        for (size_t t = 6 * size_t(c); t < 6 * size_t(c) + 6; t += 3) {
            const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
            const glm::dvec2 a = corner[i0 - 4 * c], b = corner[i1 - 4 * c], d = corner[i2 - 4 * c];
            const double det = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
            if (std::abs(det) < 1e-12) continue; // edge-on from above: hides nothing
            const int x0 = std::max(0, int(std::floor((std::min({a.x, b.x, d.x}) - lo.x) / cell)));
            const int x1 = std::min(nx - 1, int(std::floor((std::max({a.x, b.x, d.x}) - lo.x) / cell)));
            const int z0 = std::max(0, int(std::floor((std::min({a.y, b.y, d.y}) - lo.y) / cell)));
            const int z1 = std::min(nz - 1, int(std::floor((std::max({a.y, b.y, d.y}) - lo.y) / cell)));
            for (int z = z0; z <= z1; ++z)
                for (int x = x0; x <= x1; ++x) {
                    const glm::dvec2 p = lo + cell * (glm::dvec2(x, z) + cell_jitter(uint32_t(x), uint32_t(z)));
                    const double w1 = ((p.x - a.x) * (d.y - a.y) - (d.x - a.x) * (p.y - a.y)) / det;
                    const double w2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
                    // Half-open on the shared diagonal: a point there belongs to one of a card's two triangles.
                    if (w1 < 0.0 || w2 < 0.0 || w1 + w2 >= 1.0) continue;
                    const glm::vec2 uv = textured ? float(1.0 - w1 - w2) * mesh.uvs[i0] + float(w1) * mesh.uvs[i1] +
                                                        float(w2) * mesh.uvs[i2]
                                                  : glm::vec2(0.0f);
                    transmittance[size_t(z) * nx + x] *= 1.0f - opacity(uv);
                }
        }
    }
    double hidden = 0.0;
    for (float t : transmittance)
        hidden += 1.0 - t;
    return hidden * cell * cell;
}

float calibrated_growth(const scene::Mesh& mesh, const scene::Material& material, const scene::Texture* texture,
                        uint32_t level, double full_area) {
    const float area_keeping = float(1u << level); // the growth that keeps the cards' total area
    if (level == 0 || !(full_area > 0.0)) return level == 0 ? 1.0f : area_keeping;
    // The covered area grows with the growth, smoothly: regula falsi (Illinois) between 1 and
    // twice the area-keeping growth (clumped crowns need less, crowns that overlap more when
    // thinned more), to 0.5 % of the area.
    double g0 = 1.0, g1 = 2.0 * area_keeping;
    double f0 = covered_area(mesh, material, texture, level, float(g0)) - full_area;
    double f1 = covered_area(mesh, material, texture, level, float(g1)) - full_area;
    if (f0 >= 0.0) return float(g0);
    if (f1 <= 0.0) return float(g1);
    int kept_side = 0;
    for (int i = 0; i < 12; ++i) {
        const double g = (g0 * f1 - g1 * f0) / (f1 - f0);
        const double f = covered_area(mesh, material, texture, level, float(g)) - full_area;
        if (std::abs(f) < 0.005 * full_area) return float(g);
        if ((f < 0.0) == (f0 < 0.0)) {
            g0 = g, f0 = f;
            if (kept_side == -1) f1 *= 0.5; // Illinois: the end that stays is halved
            kept_side = -1;
        } else {
            g1 = g, f1 = f;
            if (kept_side == 1) f0 *= 0.5;
            kept_side = 1;
        }
    }
    return float((g0 * f1 - g1 * f0) / (f1 - f0));
}

namespace {

/// FNV-1a over `bytes`, continuing from `h`.
uint64_t fnv1a(const void* bytes, size_t n, uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

} // namespace

std::array<float, kCardLods> calibrated_growths(const scene::Mesh& mesh, const scene::Material& material,
                                                const scene::Texture* texture) {
    uint64_t key = fnv1a(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    key = fnv1a(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), key);
    key = fnv1a(mesh.uvs.data(), mesh.uvs.size() * sizeof(glm::vec2), key);
    const float alpha[3] = {float(material.alpha_mode), material.alpha_cutoff, material.base_color_factor.a};
    key = fnv1a(alpha, sizeof alpha, key);
    if (texture) key = fnv1a(texture->rgba.data(), texture->rgba.size(), key);
    static std::mutex mutex;
    static std::unordered_map<uint64_t, std::array<float, kCardLods>> known;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = known.find(key); it != known.end()) return it->second;
    }
    std::array<float, kCardLods> growths{1.0f};
    const double full = covered_area(mesh, material, texture, 0, 1.0f);
    for (uint32_t level = 1; level < kCardLods; ++level)
        growths[level] = calibrated_growth(mesh, material, texture, level, full);
    const std::lock_guard<std::mutex> lock(mutex);
    known.emplace(key, growths);
    return growths;
}

} // namespace kmr
