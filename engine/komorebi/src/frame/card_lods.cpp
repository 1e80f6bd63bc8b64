#include "frame/card_lods.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kmr {

namespace {

/// Whether card `k` survives at `level`: a multiplicative hash of k below 2^32 / 4^level
/// (Knuth's constant spreads consecutive cards evenly; the threshold test nests the levels).
bool kept(uint32_t k, uint32_t level) {
    const uint64_t h = uint32_t(k * 2654435761u);
    return h < (uint64_t(1) << 32) >> (2 * level);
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
    // Cells of a sixteenth of a card's side over the crown's footprint, widened by the
    // growth: each card spans ~256 of them, enough for its alpha's share (at most 2048 a
    // side, for sparse cards over a wide area).
    const std::optional<float> side = card_side(mesh, material);
    if (!side || mesh.positions.empty()) return 0.0;
    const double reach = grow * *side;
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : mesh.positions)
        lo = glm::min(lo, glm::dvec2(p.x, p.z)), hi = glm::max(hi, glm::dvec2(p.x, p.z));
    lo -= reach, hi += reach;
    const double cell = std::max(*side / 16.0, std::max(hi.x - lo.x, hi.y - lo.y) / 2048.0);
    const int nx = int(std::ceil((hi.x - lo.x) / cell)), nz = int(std::ceil((hi.y - lo.y) / cell));
    std::vector<float> transmittance(size_t(nx) * size_t(nz), 1.0f);
    const bool textured = texture && texture->width && texture->height && !mesh.uvs.empty() &&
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
    const scene::Mesh thinned = level == 0 ? scene::Mesh{} : thinned_cards(mesh, level, grow);
    const scene::Mesh& m = level == 0 ? mesh : thinned;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
        const glm::dvec2 a(m.positions[i0].x, m.positions[i0].z), b(m.positions[i1].x, m.positions[i1].z),
            c(m.positions[i2].x, m.positions[i2].z);
        const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (std::abs(det) < 1e-12) continue; // edge-on from above: hides nothing
        const int x0 = std::max(0, int(std::floor((std::min({a.x, b.x, c.x}) - lo.x) / cell)));
        const int x1 = std::min(nx - 1, int(std::floor((std::max({a.x, b.x, c.x}) - lo.x) / cell)));
        const int z0 = std::max(0, int(std::floor((std::min({a.y, b.y, c.y}) - lo.y) / cell)));
        const int z1 = std::min(nz - 1, int(std::floor((std::max({a.y, b.y, c.y}) - lo.y) / cell)));
        for (int z = z0; z <= z1; ++z)
            for (int x = x0; x <= x1; ++x) {
                const glm::dvec2 p = lo + cell * glm::dvec2(x + 0.5, z + 0.5);
                const double w1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
                const double w2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
                // Half-open on the shared diagonal: a cell there belongs to one of a card's two triangles.
                if (w1 < 0.0 || w2 < 0.0 || w1 + w2 >= 1.0) continue;
                const glm::vec2 uv =
                    m.uvs.empty() ? glm::vec2(0.0f)
                                  : float(1.0 - w1 - w2) * m.uvs[i0] + float(w1) * m.uvs[i1] + float(w2) * m.uvs[i2];
                transmittance[size_t(z) * nx + x] *= 1.0f - opacity(uv);
            }
    }
    double hidden = 0.0;
    for (float t : transmittance)
        hidden += 1.0 - t;
    return hidden * cell * cell;
}

float calibrated_growth(const scene::Mesh& mesh, const scene::Material& material, const scene::Texture* texture,
                        uint32_t level) {
    const float area_keeping = float(1u << level); // the growth that keeps the cards' total area
    if (level == 0) return 1.0f;
    const double target = covered_area(mesh, material, texture, 0, 1.0f);
    if (!(target > 0.0)) return area_keeping;
    // The covered area grows with the growth; thinned crowns overlap less, so the answer lies
    // below 2^level (searched up to twice that for crowns that overlap more when thinned).
    float lo = 1.0f, hi = 2.0f * area_keeping;
    for (int i = 0; i < 12; ++i) {
        const float mid = 0.5f * (lo + hi);
        (covered_area(mesh, material, texture, level, mid) < target ? lo : hi) = mid;
    }
    return 0.5f * (lo + hi);
}

uint32_t card_lod_for(float side, double footprint, double texels_per_card) {
    if (!(side > 0.0f) || !(footprint > 0.0)) return 0;
    const double fit = std::floor(std::log2(texels_per_card * footprint / side));
    return uint32_t(std::clamp(fit, 0.0, double(kCardLods - 1)));
}

} // namespace kmr
