// Procedural leaf textures: the alpha channel is the leaf silhouette the sun pass
// alpha-tests, so its shape is what the gaps between leaves are made of.

#include "komorebi/scene/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace kmr::scene {
namespace {

/// Distance from p to segment ab.
float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(p - (a + t * ab));
}

/// Whether leaf-space point p (x in [-0.5, 0.5] across, y in [0, 1] from petiole to
/// tip) is inside the leaf. `vein` gets darkening in [0, 1] for the colour.
bool inside_leaf(LeafShape shape, glm::vec2 p, float& vein) {
    vein = 0.0f;
    switch (shape) {
    case LeafShape::Lobed: {
        // Polar outline around the blade centre: five lobes (cos 2.5 theta peaks at 0,
        // +-72, +-144 degrees from the tip), a notch at the petiole, lower lobes smaller.
        const glm::vec2 c(0.0f, 0.42f);
        const glm::vec2 d = p - c;
        const float theta = std::atan2(d.x, d.y); // 0 toward the tip
        const float lobes = std::pow(std::abs(std::cos(2.5f * theta)), 2.0f);
        const float lower = 1.0f - 0.3f * (1.0f - std::cos(theta)) / 2.0f;
        const float r = 0.6f * (0.55f + 0.45f * lobes) * lower;
        const bool stem = std::abs(p.x) < 0.02f && p.y < c.y;
        vein = std::abs(std::sin(2.5f * theta)) < 0.06f ? 0.35f : 0.0f;
        return glm::length(d) < r || stem;
    }
    case LeafShape::Ovate: {
        const float t = (p.y - 0.12f) / 0.88f; // blade from y = 0.12 to the tip
        if (t < 0.0f) return std::abs(p.x) < 0.02f;
        float w = 0.47f * std::pow(std::sin(glm::pi<float>() * std::pow(t, 0.8f)), 0.9f);
        w *= 1.0f - 0.07f * std::abs(std::sin(38.0f * t)); // serrated edge
        vein = std::abs(p.x) < 0.015f ? 0.35f : 0.0f;
        return std::abs(p.x) < w;
    }
    case LeafShape::Needles: {
        const glm::vec2 base(0.0f, 0.03f);
        for (int k = 0; k < 7; ++k) {
            const float a = glm::radians(-33.0f + 11.0f * static_cast<float>(k));
            const glm::vec2 tip = base + 0.93f * glm::vec2(0.55f * std::sin(a), std::cos(a));
            if (segment_distance(p, base, tip) < 0.03f) return true;
        }
        return false;
    }
    }
    return false;
}

uint8_t to_srgb8(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<uint8_t>(std::lround(s * 255.0f));
}

} // namespace

Texture leaf_texture(LeafShape shape, uint32_t size) {
    static constexpr const char* kNames[] = {"leaf_lobed", "leaf_ovate", "leaf_needles"};
    Texture tex;
    tex.name = kNames[static_cast<int>(shape)];
    tex.width = tex.height = size;
    tex.rgba.resize(size_t(size) * size * 4);
    constexpr float kSub = 4.0f; // 4x4 supersampling for anti-aliased alpha
    for (uint32_t j = 0; j < size; ++j)
        for (uint32_t i = 0; i < size; ++i) {
            int covered = 0;
            float vein_sum = 0.0f;
            for (float sj = 0.0f; sj < kSub; sj += 1.0f)
                for (float si = 0.0f; si < kSub; si += 1.0f) {
                    const float u = (static_cast<float>(i) + (si + 0.5f) / kSub) / static_cast<float>(size);
                    const float v = (static_cast<float>(j) + (sj + 0.5f) / kSub) / static_cast<float>(size);
                    float vein = 0.0f;
                    if (inside_leaf(shape, {u - 0.5f, 1.0f - v}, vein)) { // row 0 = tip
                        ++covered;
                        vein_sum += vein;
                    }
                }
            // Colour is the shade of the leaf (white times the material factor) with
            // darker veins and a lighter tip; texels outside keep it to avoid dark fringes.
            const float vein = covered ? vein_sum / static_cast<float>(covered) : 0.0f;
            const float tone =
                (1.0f - vein) * (0.8f + 0.2f * (1.0f - static_cast<float>(j) / static_cast<float>(size)));
            uint8_t* px = &tex.rgba[(size_t(j) * size + i) * 4];
            px[0] = px[1] = px[2] = to_srgb8(tone);
            px[3] = static_cast<uint8_t>(std::lround(255.0f * static_cast<float>(covered) / (kSub * kSub)));
        }
    return tex;
}

} // namespace kmr::scene
