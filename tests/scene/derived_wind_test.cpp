// derive_wind: trees that arrive without wind data (as assets from other tools do) get it
// from their shape. Checked on the generator's own card tree with its wind data removed
// (the generator's weights are the reference the derived ones are compared with), on
// instanced copies, beside a table and a ground that must stay still, and through load_gltf.

#include "komorebi/scene/derived_wind.hpp"
#include "komorebi/scene/gltf.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

namespace kmr::scene {
namespace {

Scene card_tree(uint32_t seed = 5u) {
    TreeParams p = tree_preset("oak_cards");
    p.sprigs = 400;
    p.sprig_texture_size = 64;
    return procedural_tree(p, seed);
}

/// The scene with every mesh's wind data dropped, as another tool would export it.
Scene without_wind(Scene s) {
    for (Mesh& m : s.meshes)
        m.wind.clear();
    return s;
}

float horizontal(glm::vec3 p) {
    return std::sqrt(p.x * p.x + p.z * p.z);
}

/// Pearson correlation of two equally long series.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i)
        ma += a[i], mb += b[i];
    ma /= double(a.size()), mb /= double(b.size());
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < a.size(); ++i)
        ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
    return ab / std::sqrt(aa * bb);
}

TEST(DerivedWind, ACardTreeGetsRigidFlutteringCardsAndABendingTrunk) {
    const Scene original = card_tree();
    Scene s = without_wind(original);
    std::vector<std::string> notes;
    ASSERT_EQ(derive_wind(s, &notes), 1u);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("'oak_cards/leaves', 'oak_cards/wood'"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("800 cards flutter"), std::string::npos) << notes[0];

    const Mesh &wood = s.meshes[0], &cards = s.meshes[1];
    ASSERT_EQ(wood.wind.size(), wood.positions.size());
    ASSERT_EQ(cards.wind.size(), cards.positions.size());
    // The trunk's foot does not move; higher up it bends more.
    float foot = 0.0f, top = 0.0f;
    for (size_t i = 0; i < wood.positions.size(); ++i) {
        const glm::vec3 p = wood.positions[i];
        if (p.y < 0.2f) foot = std::max(foot, wood.wind[i].branch_weight);
        if (horizontal(p) < 0.5f && p.y > 8.0f) top = std::max(top, wood.wind[i].branch_weight);
        ASSERT_LT(glm::length(wood.wind[i].pivot - glm::vec3(0.0f)), 0.3f) << "wood bends around the trunk's foot";
        ASSERT_EQ(wood.wind[i].flutter_weight, 0.0f);
    }
    EXPECT_LT(foot, 0.02f);
    EXPECT_GT(top, 0.03f);

    // Card c is vertices 4c..4c+3: one weight, pivot and phase; flutter 0 at the vertex
    // nearest the trunk and 1 at the farthest from it.
    const size_t n = cards.positions.size() / 4;
    std::set<float> phases;
    std::vector<double> derived, generated;
    for (size_t c = 0; c < n; ++c) {
        const WindVertex* w = &cards.wind[4 * c];
        float lo = 2.0f, hi = -1.0f;
        for (int k = 0; k < 4; ++k) {
            ASSERT_EQ(w[k].branch_weight, w[0].branch_weight) << c;
            ASSERT_EQ(w[k].phase, w[0].phase) << c;
            ASSERT_EQ(w[k].pivot, w[0].pivot) << c;
            lo = std::min(lo, w[k].flutter_weight), hi = std::max(hi, w[k].flutter_weight);
        }
        ASSERT_EQ(lo, 0.0f) << c;
        ASSERT_FLOAT_EQ(hi, 1.0f) << c;
        phases.insert(w[0].phase);
        derived.push_back(w[0].branch_weight);
        generated.push_back(original.meshes[1].wind[4 * c].branch_weight);
    }
    EXPECT_GE(phases.size(), n * 99 / 100) << "a phase per card";
    const double r = correlation(derived, generated);
    std::printf("derived card weights against the generator's own: correlation %.2f\n", r);
    EXPECT_GT(r, 0.4) << "outer, higher cards move more, as the generator's branches make them";
}

TEST(DerivedWind, TablesGroundAndTreesWithWindAreLeftAlone) {
    Scene s = ground_plane(20.0f);
    s.append(box({1.0f, 0.375f, 0.5f}, {0.6f, 0.375f, 0.4f}, "table")); // under the crown
    s.append(procedural_tree(tree_preset("maple"), 3u, {12.0f, 0.0f, 0.0f}));
    const std::vector<WindVertex> maple_leaves = s.meshes.back().wind;
    s.append(without_wind(card_tree()));
    ASSERT_EQ(derive_wind(s), 1u);
    for (const Mesh& m : s.meshes) {
        if (m.name == "ground" || m.name == "table")
            EXPECT_TRUE(m.wind.empty()) << m.name;
        else
            EXPECT_EQ(m.wind.size(), m.positions.size()) << m.name;
    }
    const Mesh& maple =
        *std::find_if(s.meshes.begin(), s.meshes.end(), [](const Mesh& m) { return m.name == "maple/leaves"; });
    ASSERT_EQ(maple.wind.size(), maple_leaves.size());
    for (size_t i = 0; i < maple_leaves.size(); ++i)
        ASSERT_EQ(maple.wind[i].phase, maple_leaves[i].phase) << "its own wind data is kept";
}

TEST(DerivedWind, InstancedCopiesAreOneTreeInTheirOwnSpace) {
    Scene s = without_wind(card_tree());
    const Scene world = without_wind(card_tree());
    for (Mesh& m : s.meshes)
        for (float x : {0.0f, 30.0f, 60.0f})
            m.instances.push_back(Instance::from_matrix(glm::mat4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1)));
    Scene placed_once = world;
    ASSERT_EQ(derive_wind(s), 1u);
    ASSERT_EQ(derive_wind(placed_once), 1u);
    for (size_t m = 0; m < s.meshes.size(); ++m)
        for (size_t i = 0; i < s.meshes[m].wind.size(); ++i) {
            ASSERT_EQ(s.meshes[m].wind[i].branch_weight, placed_once.meshes[m].wind[i].branch_weight);
            ASSERT_EQ(s.meshes[m].wind[i].pivot, placed_once.meshes[m].wind[i].pivot) << "in the mesh's own space";
        }
}

TEST(DerivedWind, AStandMergedIntoOneMeshStaysStillAndSaysSo) {
    Scene s = without_wind(card_tree());
    Mesh& cards = s.meshes[1];
    const size_t n = cards.positions.size();
    for (size_t i = 0; i < n; ++i) // a second crown 80 m away, in the same mesh
        cards.positions.push_back(cards.positions[i] + glm::vec3(80.0f, 0.0f, 0.0f));
    const size_t indices = cards.indices.size();
    for (size_t i = 0; i < indices; ++i)
        cards.indices.push_back(cards.indices[i] + uint32_t(n));
    cards.normals.insert(cards.normals.end(), cards.normals.begin(), cards.normals.end());
    cards.uvs.insert(cards.uvs.end(), cards.uvs.begin(), cards.uvs.end());
    s.meshes.erase(s.meshes.begin()); // no trunk
    std::vector<std::string> notes;
    EXPECT_EQ(derive_wind(s, &notes), 0u);
    EXPECT_TRUE(s.meshes[0].wind.empty());
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("left still"), std::string::npos) << notes[0];
}

TEST(DerivedWind, LoadGltfDerivesItAndSaysSoUnlessAskedNotTo) {
    const std::string path = (test::temp_dir() / "tree_without_wind.glb").string();
    save_gltf(without_wind(card_tree()), path);
    std::vector<std::string> warnings;
    const Scene derived = load_gltf(path, &warnings);
    for (const Mesh& m : derived.meshes)
        EXPECT_EQ(m.wind.size(), m.positions.size()) << m.name;
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("wind derived"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("derive_wind = false"), std::string::npos) << warnings[0];

    warnings.clear();
    const Scene still = load_gltf(path, &warnings, {.derive_wind = false});
    for (const Mesh& m : still.meshes)
        EXPECT_TRUE(m.wind.empty()) << m.name;
    EXPECT_TRUE(warnings.empty());

    // A tree saved with its wind loads it back untouched and unremarked.
    save_gltf(card_tree(), path);
    warnings.clear();
    const Scene own = load_gltf(path, &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(own.meshes[1].wind[7].phase, card_tree().meshes[1].wind[7].phase);
}

} // namespace
} // namespace kmr::scene
