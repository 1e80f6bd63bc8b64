// The levels of detail the upload builds: a crown of cards thinned with its total area kept
// and its levels nested, a tree's wood simplified with errors that grow with the level, and
// what is neither left alone.

#include "frame/card_lods.hpp"
#include "frame/surface_lods.hpp"
#include "komorebi/scene/procedural.hpp"

#include <gtest/gtest.h>
#include <set>

using namespace kmr;

namespace {

double card_area(const scene::Mesh& m) {
    double a = 0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        a += 0.5 * glm::length(glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                          m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
    return a;
}

std::set<std::pair<float, float>> card_uv_centres(const scene::Mesh& m) {
    std::set<std::pair<float, float>> out; // a card's wind phase and pivot x name it across levels
    for (size_t v = 0; v < m.positions.size(); v += 4)
        out.insert({m.wind[v].phase, m.wind[v].pivot.x});
    return out;
}

} // namespace

TEST(CardLods, ThinnedLevelsKeepTheCrownsAreaAndNest) {
    const scene::Scene maple = scene::procedural_tree(scene::tree_preset("maple"), 2u);
    const scene::Mesh& leaves = maple.meshes[1];
    ASSERT_TRUE(card_side(leaves, maple.materials[leaves.material]).has_value());
    EXPECT_NEAR(*card_side(leaves, maple.materials[leaves.material]), 0.085f, 0.01f);    // 7-10 cm leaves
    EXPECT_FALSE(card_side(maple.meshes[0], maple.materials[maple.meshes[0].material])); // the wood is no cards
    const double full = card_area(leaves);
    std::set<std::pair<float, float>> finer = card_uv_centres(leaves);
    for (uint32_t level = 1; level < kCardLods; ++level) {
        const scene::Mesh thinned = thinned_cards(leaves, level);
        const double kept = double(thinned.positions.size() / 4) / double(leaves.positions.size() / 4);
        EXPECT_NEAR(kept, 1.0 / double(1u << (2 * level)), 0.1 / double(1u << (2 * level))) << level;
        EXPECT_NEAR(card_area(thinned) / full, 1.0, 0.1) << "same total area at level " << level;
        const std::set<std::pair<float, float>> coarser = card_uv_centres(thinned);
        for (const auto& c : coarser)
            ASSERT_TRUE(finer.count(c)) << "level " << level << " keeps a card level " << level - 1 << " dropped";
        finer = coarser;
    }
}

TEST(CardLods, LevelFollowsTheFootprint) {
    EXPECT_EQ(card_lod_for(0.1f, 0.01), 0u); // cards 10 texels wide
    EXPECT_EQ(card_lod_for(0.1f, 0.11), 1u); // thinned cards 0.2 m, under 2 texels
    EXPECT_EQ(card_lod_for(0.1f, 10.0), kCardLods - 1);
    EXPECT_EQ(card_lod_for(0.0f, 1.0), 0u);
}

TEST(SurfaceLods, InstancedWoodSimplifiesWithGrowingError) {
    scene::Scene oak = scene::procedural_tree(scene::tree_preset("oak_cards"), 1u);
    scene::Mesh wood = oak.meshes[0];
    const scene::Material& bark = oak.materials[wood.material];
    EXPECT_TRUE(simplified_levels(wood, bark).empty()) << "a mesh placed once keeps full detail";
    wood.instances.resize(2);
    const std::vector<SurfaceLod> levels = simplified_levels(wood, bark);
    ASSERT_FALSE(levels.empty());
    size_t previous = wood.indices.size();
    float error = 0.0f;
    for (const SurfaceLod& l : levels) {
        EXPECT_LT(l.indices.size(), previous);
        EXPECT_GE(l.error, error);
        for (uint32_t i : l.indices)
            ASSERT_LT(i, wood.positions.size());
        previous = l.indices.size(), error = l.error;
    }
    EXPECT_LT(levels.front().indices.size() * 2, wood.indices.size());
    EXPECT_GT(error, 0.0f);
    EXPECT_LT(error, 18.0f); // within the tree's size
}
