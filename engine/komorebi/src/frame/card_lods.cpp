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

scene::Mesh thinned_cards(const scene::Mesh& mesh, uint32_t level) {
    scene::Mesh out;
    out.name = mesh.name + "@lod" + std::to_string(level);
    out.material = mesh.material;
    out.casts = mesh.casts;
    out.receives = mesh.receives;
    const float grow = float(1u << level);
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

uint32_t card_lod_for(float side, double footprint, double texels_per_card) {
    if (!(side > 0.0f) || !(footprint > 0.0)) return 0;
    const double fit = std::floor(std::log2(texels_per_card * footprint / side));
    return uint32_t(std::clamp(fit, 0.0, double(kCardLods - 1)));
}

} // namespace kmr
