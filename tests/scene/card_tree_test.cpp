// Trees built the way game assets are: crossed pairs of alpha-masked sprig cards, each
// painted with many leaves. Checked for the geometry asked for, the sprig texture's
// coverage, the wind data, unchanged single-leaf trees and, with the Embree reference, a
// dense crown seen from the zenith.

#include "komorebi/base/error.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

namespace kmr::scene {
namespace {

/// oak_cards with fewer sprigs and a small texture, for the geometry tests.
TreeParams light_card_tree() {
    TreeParams p = tree_preset("oak_cards");
    p.sprigs = 400;
    p.sprig_texture_size = 64;
    return p;
}

/// The four corners of card c.
const glm::vec3* card(const Mesh& m, size_t c) {
    return &m.positions[4 * c];
}

glm::vec3 centre(const glm::vec3* q) {
    return 0.25f * (q[0] + q[1] + q[2] + q[3]);
}

/// The normalised radius of q in the broadleaf crown envelope procedural_tree grows into
/// (an ellipsoid with its top at the crown top, half height 0.55 (height - crown_base)),
/// each semi-axis widened by `margin`: <= 1 inside.
float envelope_radius(const TreeParams& p, glm::vec3 q, float margin) {
    const float a = 0.55f * (p.height - p.crown_base);
    const float r = p.crown_radius + margin, dy = (q.y - (p.height - a)) / (a + margin);
    return std::sqrt((q.x * q.x + q.z * q.z) / (r * r) + dy * dy);
}

/// Share of texels whose alpha passes the 0.5 cutoff.
double coverage(const Texture& t) {
    size_t opaque = 0;
    for (size_t i = 3; i < t.rgba.size(); i += 4)
        opaque += t.rgba[i] >= 128;
    return static_cast<double>(opaque) / (double(t.width) * t.height);
}

uint64_t fnv1a(uint64_t h, const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i)
        h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

template <class T> uint64_t fnv1a(uint64_t h, const std::vector<T>& v) {
    return fnv1a(h, v.data(), v.size() * sizeof(T));
}

/// FNV-1a of every mesh's name and vertex data and every texture's texels.
uint64_t scene_hash(const Scene& s) {
    uint64_t h = 14695981039346656037ULL;
    for (const Mesh& m : s.meshes) {
        h = fnv1a(h, m.name.data(), m.name.size());
        h = fnv1a(h, m.positions);
        h = fnv1a(h, m.normals);
        h = fnv1a(h, m.uvs);
        h = fnv1a(h, m.wind);
        h = fnv1a(h, m.indices);
    }
    for (const Texture& t : s.textures)
        h = fnv1a(h, t.rgba);
    return h;
}

TEST(CardTree, FoliageIsCrossedPairsOfMaskedCards) {
    const TreeParams p = light_card_tree();
    const Scene s = procedural_tree(p, 2u);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].name, "oak_cards/wood");
    const Mesh& cards = s.meshes[1];
    EXPECT_EQ(cards.name, "oak_cards/leaves");
    const size_t n = 2 * size_t(p.sprigs);
    EXPECT_EQ(cards.positions.size(), 4 * n);
    EXPECT_EQ(cards.normals.size(), 4 * n);
    EXPECT_EQ(cards.uvs.size(), 4 * n);
    ASSERT_EQ(cards.indices.size(), 6 * n);
    for (size_t c = 0; c < n; ++c) {
        const uint32_t v = static_cast<uint32_t>(4 * c);
        const std::vector<uint32_t> tri(cards.indices.begin() + long(6 * c), cards.indices.begin() + long(6 * c + 6));
        ASSERT_EQ(tri, (std::vector<uint32_t>{v, v + 1, v + 2, v, v + 2, v + 3})) << c;
        ASSERT_EQ(cards.uvs[v], glm::vec2(0, 1));     // attachment edge: the twig's base row
        ASSERT_EQ(cards.uvs[v + 2], glm::vec2(1, 0)); // far edge: row 0
    }
    const Material& mat = s.materials[cards.material];
    EXPECT_EQ(mat.alpha_mode, AlphaMode::Mask);
    EXPECT_EQ(mat.alpha_cutoff, 0.5f);
    ASSERT_GE(mat.base_color_texture, 0);
    const Texture& tex = s.textures[size_t(mat.base_color_texture)];
    EXPECT_EQ(tex.width, p.sprig_texture_size);
    EXPECT_EQ(tex.name.rfind("sprig_", 0), 0u) << tex.name;
}

TEST(CardTree, CardsAreSquaresOfTheAskedSize) {
    const TreeParams p = light_card_tree();
    const Scene tree = procedural_tree(p, 3u);
    const Mesh& cards = tree.meshes[1];
    float smallest = 1e9f, largest = 0.0f;
    for (size_t c = 0; c < cards.positions.size() / 4; ++c) {
        const glm::vec3* q = card(cards, c);
        const glm::vec3 across = q[1] - q[0], along = q[3] - q[0];
        const float side = glm::length(across);
        ASSERT_NEAR(glm::length(along), side, 1e-4f) << c;
        ASSERT_NEAR(glm::length(q[2] - q[1]), side, 1e-4f) << c;
        ASSERT_NEAR(glm::dot(across, along), 0.0f, 1e-4f) << c;
        ASSERT_GE(side, p.sprig_min - 1e-4f) << c;
        ASSERT_LE(side, p.sprig_max + 1e-4f) << c;
        // The normal is the face's, turned up, so the card is lit like a leaf.
        const glm::vec3 n = cards.normals[4 * c];
        ASSERT_NEAR(glm::dot(n, glm::normalize(glm::cross(across, along))), 1.0f, 1e-4f) << c;
        ASSERT_GE(n.y, 0.0f) << c;
        smallest = std::min(smallest, side), largest = std::max(largest, side);
    }
    EXPECT_LT(smallest, p.sprig_min + 0.05f) << "sizes are spread over the range";
    EXPECT_GT(largest, p.sprig_max - 0.05f);
}

TEST(CardTree, PairsCrossAtRightAnglesThroughOneCentre) {
    const TreeParams p = light_card_tree();
    const Scene tree = procedural_tree(p, 4u);
    const Mesh& cards = tree.meshes[1];
    for (size_t k = 0; k < size_t(p.sprigs); ++k) {
        const glm::vec3 *a = card(cards, 2 * k), *b = card(cards, 2 * k + 1);
        ASSERT_LT(glm::length(centre(a) - centre(b)), 1e-4f) << k;
        ASSERT_LT(glm::length(0.5f * (a[0] + a[1]) - 0.5f * (b[0] + b[1])), 1e-4f) << k << ": one attachment point";
        ASSERT_NEAR(std::abs(glm::dot(glm::normalize(a[3] - a[0]), glm::normalize(b[3] - b[0]))), 1.0f, 1e-4f)
            << k << ": one axis";
        ASSERT_NEAR(glm::dot(cards.normals[8 * k], cards.normals[8 * k + 4]), 0.0f, 1e-4f) << k;
    }
}

TEST(CardTree, CardsHangInsideTheCrownEnvelope) {
    const TreeParams p = light_card_tree();
    const glm::vec3 base(5.0f, 0.0f, -2.0f);
    const Scene tree = procedural_tree(p, 5u, base);
    const Mesh& cards = tree.meshes[1];
    for (size_t c = 0; c < cards.positions.size() / 4; ++c) {
        const glm::vec3* q = card(cards, c);
        ASSERT_LE(envelope_radius(p, 0.5f * (q[0] + q[1]) - base, 0.0f), 1.0f + 1e-4f) << c << ": attachment";
        for (int v = 0; v < 4; ++v)
            ASSERT_LE(envelope_radius(p, q[v] - base, p.sprig_max), 1.0f) << c << " corner " << v;
    }
}

TEST(CardTree, WindFluttersFromTheAttachmentEdge) {
    const TreeParams p = light_card_tree();
    const Scene tree = procedural_tree(p, 6u);
    const Mesh& cards = tree.meshes[1];
    ASSERT_EQ(cards.wind.size(), cards.positions.size());
    size_t distinct_phases = 0;
    for (size_t c = 0; c < cards.positions.size() / 4; ++c) {
        const WindVertex* w = &cards.wind[4 * c];
        ASSERT_EQ(w[0].flutter_weight, 0.0f) << c;
        ASSERT_EQ(w[1].flutter_weight, 0.0f) << c;
        ASSERT_EQ(w[2].flutter_weight, 1.0f) << c;
        ASSERT_EQ(w[3].flutter_weight, 1.0f) << c;
        for (int v = 0; v < 4; ++v) {
            ASSERT_EQ(w[v].branch_weight, w[0].branch_weight) << c << ": the attachment point's weight";
            ASSERT_EQ(w[v].phase, w[0].phase) << c;
            ASSERT_EQ(w[v].pivot, w[0].pivot) << c;
        }
        ASSERT_GT(w[0].branch_weight, 0.15f) << c << ": more than the trunk top, at most a twig tip";
        ASSERT_LE(w[0].branch_weight, 1.0f) << c;
        ASSERT_GE(w[0].phase, 0.0f) << c;
        ASSERT_LT(w[0].phase, 1.0f) << c;
        distinct_phases += c > 0 && w[0].phase != cards.wind[4 * (c - 1)].phase;
    }
    EXPECT_GT(distinct_phases, cards.positions.size() / 4 - 3) << "every card its own phase";
}

TEST(SprigTexture, HalfItsTexelsPassTheCutoffWhateverTheLeaves) {
    for (LeafShape shape : {LeafShape::Lobed, LeafShape::Ovate, LeafShape::Needles})
        for (int leaves : {24, 48, 96}) {
            const Texture t = sprig_texture(shape, 256, leaves, 9u);
            ASSERT_EQ(t.rgba.size(), 256u * 256u * 4u);
            const double f = coverage(t);
            std::printf("%s, %d leaves: %.3f of texels at alpha >= 0.5\n", t.name.c_str(), leaves, f);
            EXPECT_GT(f, 0.35) << t.name << ' ' << leaves;
            EXPECT_LT(f, 0.60) << t.name << ' ' << leaves;
        }
}

TEST(SprigTexture, TwigEntersTheAttachmentEdgeAndTheRestOfTheBorderIsClear) {
    const uint32_t n = 512;
    const Texture t = sprig_texture(LeafShape::Lobed, n, 48, 3u);
    auto alpha = [&](uint32_t i, uint32_t j) { return t.rgba[(size_t(j) * n + i) * 4 + 3]; };
    for (uint32_t k = 0; k < n; ++k) {
        ASSERT_EQ(alpha(k, 0), 0) << k;
        ASSERT_EQ(alpha(0, k), 0) << k;
        ASSERT_EQ(alpha(n - 1, k), 0) << k;
        if (k < n / 2 - 8 || k > n / 2 + 8) {
            ASSERT_EQ(alpha(k, n - 1), 0) << k;
        }
    }
    EXPECT_EQ(alpha(n / 2, n - 1), 255) << "the twig's base, where the card hangs from";
    size_t partial = 0; // anti-aliased edges
    for (size_t i = 3; i < t.rgba.size(); i += 4)
        partial += t.rgba[i] > 0 && t.rgba[i] < 255;
    EXPECT_GT(partial, size_t(n) * 4);
}

TEST(SprigTexture, SameSeedSameTextureOtherSeedOther) {
    const Texture a = sprig_texture(LeafShape::Ovate, 128, 48, 1u), b = sprig_texture(LeafShape::Ovate, 128, 48, 1u),
                  c = sprig_texture(LeafShape::Ovate, 128, 48, 2u);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_NE(a.rgba, c.rgba);
}

TEST(SprigTexture, BadSizesAreInputErrors) {
    EXPECT_THROW(sprig_texture(LeafShape::Lobed, 8, 48, 1u), InputError);
    EXPECT_THROW(sprig_texture(LeafShape::Lobed, 64, -1, 1u), InputError);
    TreeParams p = light_card_tree();
    p.sprig_max = 0.5f * p.sprig_min;
    EXPECT_THROW(procedural_tree(p, 1u), InputError);
}

// Recorded from procedural_tree before sprig cards existed (x86-64, GCC, Release): trees
// without sprigs must keep their exact random stream and geometry.
TEST(CardTree, TreesWithoutSprigsAreUnchanged) {
    EXPECT_EQ(scene_hash(procedural_tree(tree_preset("maple"), 1u)), 0x7d361b9bf2614a2cULL);
    EXPECT_EQ(scene_hash(procedural_tree(tree_preset("birch"), 1u)), 0x0dfbebdcb2d40a5dULL);
    EXPECT_EQ(scene_hash(procedural_tree(tree_preset("pine"), 1u)), 0x9a2e1ad4a911dac6ULL);
    EXPECT_EQ(scene_hash(procedural_tree(TreeParams{}, 7u)), 0x1463e43298ab6cb2ULL);
}

TEST(TreePreset, UnknownNamesListOakCards) {
    try {
        tree_preset("oak");
        FAIL() << "no throw";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("oak_cards"), std::string::npos) << e.what();
    }
}

// Seen from the zenith a dense broadleaf crown (LAI 3-5) lets 10-25 % of the sky through
// inside its footprint: vertical rays on a 10 cm grid through the alpha-tested cards.
TEST(OakCards, ZenithGapFractionIsThatOfADenseCrown) {
    const TreeParams p = tree_preset("oak_cards");
    const auto start = std::chrono::steady_clock::now();
    const Scene tree = procedural_tree(p, 1u);
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Mesh& cards = tree.meshes[1];
    ASSERT_EQ(cards.positions.size(), 8u * size_t(p.sprigs));
    const reference::ReferenceScene rs(tree);
    size_t rays = 0, open = 0;
    constexpr float kStep = 0.1f;
    for (float x = -p.crown_radius + 0.5f * kStep; x < p.crown_radius; x += kStep)
        for (float z = -p.crown_radius + 0.5f * kStep; z < p.crown_radius; z += kStep) {
            if (x * x + z * z > p.crown_radius * p.crown_radius) continue;
            ++rays;
            open += rs.transmittance({x, p.height + 2.0, z}, {0.0, -1.0, 0.0}) > 0.5f;
        }
    const double gap = static_cast<double>(open) / static_cast<double>(rays);
    const Texture& tex = tree.textures[size_t(tree.materials[cards.material].base_color_texture)];
    std::printf("oak_cards: %zu cards, %zu triangles (%zu of wood), texture %u^2 at %.3f coverage, built in %.2f s; "
                "zenith gap fraction %.3f over %zu rays\n",
                cards.positions.size() / 4, (cards.indices.size() + tree.meshes[0].indices.size()) / 3,
                tree.meshes[0].indices.size() / 3, tex.width, coverage(tex), build_s, gap, rays);
    RecordProperty("gap_fraction", std::to_string(gap));
    EXPECT_GT(gap, 0.08) << "light must get through";
    EXPECT_LT(gap, 0.30) << "a dense crown";
}

} // namespace
} // namespace kmr::scene
