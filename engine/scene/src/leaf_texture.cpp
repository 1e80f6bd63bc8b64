// Procedural leaf textures: the alpha channel is the leaf silhouette the sun pass
// alpha-tests, so its shape is what the gaps between leaves are made of.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "mesh_build.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <vector>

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

/// Share of the leaf-space rectangle ([-0.5, 0.5] x [0, 1]) the silhouette covers.
float silhouette_area(LeafShape shape) {
    constexpr float kGrid = 64.0f;
    int covered = 0;
    float vein = 0.0f;
    for (float j = 0.5f; j < kGrid; j += 1.0f)
        for (float i = 0.5f; i < kGrid; i += 1.0f)
            covered += inside_leaf(shape, {i / kGrid - 0.5f, j / kGrid}, vein);
    return static_cast<float>(covered) / (kGrid * kGrid);
}

/// A sprig texture being painted: per texel a 4x4 supersample coverage mask and a shade,
/// in texture space (u right, v down, both in [0, 1]). Later strokes paint over earlier ones.
class SprigCanvas {
  public:
    explicit SprigCanvas(uint32_t size) : size_(size), mask_(size_t(size) * size, 0), shade_(mask_.size(), 0.9f) {}

    /// A twig of half width `half_width` from a to b.
    void twig(glm::vec2 a, glm::vec2 b, float half_width, float shade) {
        paint(glm::min(a, b) - half_width, glm::max(a, b) + half_width,
              [&](glm::vec2 t) { return segment_distance(t, a, b) < half_width ? shade : -1.0f; });
    }

    /// Leaf `shape` from its petiole at `base` along unit `axis` over `length`, clipped to
    /// the leaf-space rectangle as leaf_texture is, shaded like it.
    void leaf(LeafShape shape, glm::vec2 base, glm::vec2 axis, float length, float shade) {
        const glm::vec2 side(-axis.y, axis.x);
        const glm::vec2 centre = base + 0.5f * length * axis;
        const float reach = 0.71f * length; // the rectangle's half diagonal
        paint(centre - reach, centre + reach, [&](glm::vec2 t) {
            const glm::vec2 p(glm::dot(t - base, side) / length, glm::dot(t - base, axis) / length);
            float vein = 0.0f;
            if (std::abs(p.x) > 0.5f || p.y < 0.0f || p.y > 1.0f || !inside_leaf(shape, p, vein)) return -1.0f;
            return shade * (1.0f - vein) * (0.8f + 0.2f * p.y);
        });
    }

    Texture texture(const std::string& name) const {
        Texture tex;
        tex.name = name;
        tex.width = tex.height = size_;
        tex.rgba.resize(mask_.size() * 4);
        for (size_t k = 0; k < mask_.size(); ++k) {
            uint8_t* px = &tex.rgba[k * 4];
            px[0] = px[1] = px[2] = to_srgb8(shade_[k]);
            px[3] = static_cast<uint8_t>(std::lround(255.0f * static_cast<float>(std::popcount(mask_[k])) / 16.0f));
        }
        return tex;
    }

  private:
    /// Paints the texels of box [lo, hi] whose subsamples `stroke` covers (it returns their
    /// shade, or < 0 outside): their mask bits are set and their shade is the stroke's mean.
    template <class Stroke> void paint(glm::vec2 lo, glm::vec2 hi, Stroke stroke) {
        const float n = static_cast<float>(size_);
        const int i0 = std::max(0, static_cast<int>(lo.x * n)),
                  i1 = std::min(int(size_) - 1, static_cast<int>(hi.x * n));
        const int j0 = std::max(0, static_cast<int>(lo.y * n)),
                  j1 = std::min(int(size_) - 1, static_cast<int>(hi.y * n));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                uint16_t bits = 0;
                float shade_sum = 0.0f;
                for (int s = 0; s < 16; ++s) {
                    const glm::vec2 t((static_cast<float>(i) + (static_cast<float>(s % 4) + 0.5f) / 4.0f) / n,
                                      (static_cast<float>(j) + (static_cast<float>(s / 4) + 0.5f) / 4.0f) / n);
                    const float shade = stroke(t);
                    if (shade < 0.0f) continue;
                    bits |= uint16_t(1u << s);
                    shade_sum += shade;
                }
                if (!bits) continue;
                const size_t k = size_t(j) * size_ + i;
                mask_[k] |= bits;
                shade_[k] = shade_sum / static_cast<float>(std::popcount(bits));
            }
    }

    uint32_t size_;
    std::vector<uint16_t> mask_;
    std::vector<float> shade_; ///< texels nothing covers keep a leaf shade: no dark fringes when filtered
};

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

Texture sprig_texture(LeafShape shape, uint32_t size, int leaves, uint32_t seed) {
    static constexpr const char* kNames[] = {"sprig_lobed", "sprig_ovate", "sprig_needles"};
    if (size < 16 || leaves < 0) throw InputError("sprig_texture: size must be >= 16 and leaves >= 0");
    detail::Rng rng(seed);
    SprigCanvas canvas(size);
    constexpr float kMargin = 0.02f; // clear border: the texture wraps (repeat) in the sampler
    constexpr float kStemShade = 0.45f;
    const float twig_width = std::max(0.004f, 1.0f / static_cast<float>(size));
    // The twig enters at the middle of the attachment edge (last row) and ends short of row 0.
    const glm::vec2 stem_base(0.5f, 1.0f), stem_tip(0.5f + rng.uniform(-0.06f, 0.06f), 0.12f);
    const glm::vec2 up = glm::normalize(stem_tip - stem_base);
    canvas.twig(stem_base, stem_tip, twig_width, kStemShade);
    // Leaf length for a painted leaf area of 1.4 textures (the overlaps near the twig leave
    // 40-45 % of it covered), whatever the silhouette's share of its rectangle.
    constexpr float kLeafArea = 1.4f;
    const float mean_length =
        std::min(0.4f, std::sqrt(kLeafArea / (static_cast<float>(std::max(1, leaves)) * silhouette_area(shape))));
    struct Placed {
        glm::vec2 base, axis;
        float length, shade;
    };
    std::vector<Placed> placed;
    for (int k = 0; k < leaves; ++k) {
        // Alternate sides up the twig, each leaf on a short stalk angled away from it.
        const float along = rng.uniform(0.1f, 1.0f);
        const float angle = (k % 2 ? 1.0f : -1.0f) * glm::radians(rng.uniform(35.0f, 85.0f));
        const glm::vec2 axis(std::cos(angle) * up.x - std::sin(angle) * up.y,
                             std::sin(angle) * up.x + std::cos(angle) * up.y);
        float stalk = rng.uniform(0.02f, 0.22f); // side shoots spread the leaves over the card
        float length = mean_length * rng.uniform(0.75f, 1.15f);
        const float shade = rng.uniform(0.8f, 1.0f);
        const glm::vec2 attach = glm::mix(stem_base, stem_tip, along);
        // Shrink leaves that would cross the border until they fit.
        auto fits = [&] {
            const glm::vec2 centre = attach + (stalk + 0.5f * length) * axis;
            const float reach = 0.71f * length + kMargin;
            return glm::all(glm::greaterThanEqual(centre - reach, glm::vec2(0.0f))) &&
                   glm::all(glm::lessThanEqual(centre + reach, glm::vec2(1.0f)));
        };
        for (int shrink = 0; shrink < 40 && !fits(); ++shrink)
            stalk *= 0.9f, length *= 0.9f;
        if (!fits()) continue;
        canvas.twig(attach, attach + stalk * axis, 0.6f * twig_width, kStemShade);
        placed.push_back({attach + stalk * axis, axis, length, shade});
    }
    // Leaves over all the wood, so no stalk cuts across a leaf.
    for (const Placed& p : placed)
        canvas.leaf(shape, p.base, p.axis, p.length, p.shade);
    return canvas.texture(kNames[static_cast<int>(shape)]);
}

} // namespace kmr::scene
