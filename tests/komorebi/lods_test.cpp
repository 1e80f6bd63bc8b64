// The levels of detail the upload builds: a crown of cards thinned with its total area kept
// and its levels nested, a tree's wood simplified with errors that grow with the level, and
// what is neither left alone.

#include "casters/card_lods.hpp"
#include "casters/surface_lods.hpp"
#include "komorebi/scene/procedural.hpp"

#include <cmath>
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
        const scene::Mesh thinned = thinned_cards(leaves, level, float(1u << level));
        const double kept = double(thinned.positions.size() / 4) / double(leaves.positions.size() / 4);
        EXPECT_NEAR(kept, 1.0 / double(1u << (2 * level)), 0.1 / double(1u << (2 * level))) << level;
        EXPECT_NEAR(card_area(thinned) / full, 1.0, 0.1) << "same total area at level " << level;
        const std::set<std::pair<float, float>> coarser = card_uv_centres(thinned);
        for (const auto& c : coarser)
            ASSERT_TRUE(finer.count(c)) << "level " << level << " keeps a card level " << level - 1 << " dropped";
        finer = coarser;
    }
}

TEST(CardLods, CalibratedGrowthHidesWhatFullDetailHides) {
    // Separate opaque cards (a 16 x 16 grid of 0.1 m squares 0.8 m apart, facing up): nothing
    // overlaps at any level, so the growth that keeps the hidden area is the one that keeps
    // the total area, 2^level (up to the share of cards a level keeps).
    scene::Mesh grid;
    for (int i = 0; i < 16 * 16; ++i) {
        const glm::vec3 c(0.8f * float(i % 16), 2.0f, 0.8f * float(i / 16));
        const uint32_t base = uint32_t(grid.positions.size());
        for (glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            grid.positions.push_back(c + 0.05f * glm::vec3(corner.x, 0.0f, corner.y));
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u})
            grid.indices.push_back(base + k);
    }
    scene::Material card;
    card.alpha_mode = scene::AlphaMode::Mask;
    EXPECT_NEAR(covered_area(grid, card, nullptr, 0, 1.0f), 16 * 16 * 0.01, 0.02 * 16 * 16 * 0.01);
    for (uint32_t level = 1; level < kCardLods; ++level) {
        const double kept = double(thinned_cards(grid, level, 1.0f).positions.size()) / double(grid.positions.size());
        const double full = covered_area(grid, card, nullptr, 0, 1.0f);
        EXPECT_NEAR(calibrated_growth(grid, card, nullptr, level, full), 1.0 / std::sqrt(kept), 0.03 / std::sqrt(kept))
            << level;
    }

    // A card-built oak's sprigs overlap their neighbours: thinned and grown 2^level times, the
    // crown would hide more sky than it does; calibrated, the same (to 2 %).
    const scene::Scene oak = scene::procedural_tree(scene::tree_preset("oak_cards"), 1u);
    const scene::Mesh& sprigs = oak.meshes[1];
    const scene::Material& m = oak.materials[sprigs.material];
    ASSERT_TRUE(card_side(sprigs, m).has_value());
    const scene::Texture* alpha = &oak.textures.at(size_t(m.base_color_texture));
    const double full = covered_area(sprigs, m, alpha, 0, 1.0f);
    for (uint32_t level = 1; level < kCardLods; ++level) {
        const float grow = calibrated_growth(sprigs, m, alpha, level, full);
        EXPECT_LT(grow, float(1u << level)) << "clumped sprigs: less than the area-keeping growth";
        EXPECT_GT(covered_area(sprigs, m, alpha, level, float(1u << level)), 1.05 * full) << level;
        EXPECT_NEAR(covered_area(sprigs, m, alpha, level, grow), full, 0.02 * full) << level;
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
