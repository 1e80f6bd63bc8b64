// procedural_forest, procedural_glade and builtin_scene: placement, ground and determinism.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/gltf.hpp"
#include "komorebi/scene/ground.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <algorithm>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace kmr::scene {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Where each tree stands: the centre of its trunk's base ring, the lowest ring of wood.
std::vector<glm::vec3> trunk_bases(const Scene& s) {
    std::vector<glm::vec3> bases;
    for (const Mesh& m : s.meshes) {
        if (!ends_with(m.name, "/wood")) continue;
        float low = 1e30f;
        for (const glm::vec3& p : m.positions)
            low = std::min(low, p.y);
        // The ring closes on a copy of its first vertex; count each corner once.
        std::vector<glm::vec3> ring;
        for (const glm::vec3& p : m.positions)
            if (p.y <= low + 1e-4f && std::find(ring.begin(), ring.end(), p) == ring.end()) ring.push_back(p);
        glm::vec3 sum(0.0f);
        for (const glm::vec3& p : ring)
            sum += p;
        bases.push_back(sum / float(ring.size()));
    }
    return bases;
}

/// The height of `ground` at (x, z), from the triangle under it; NaN off the mesh.
float ground_height(const Mesh& ground, float x, float z) {
    for (size_t t = 0; t < ground.indices.size(); t += 3) {
        const glm::vec3 a = ground.positions[ground.indices[t]], b = ground.positions[ground.indices[t + 1]],
                        c = ground.positions[ground.indices[t + 2]];
        glm::vec3 w;
        if (test::barycentric_xz(a, b, c, x, z, w) && w.x >= -1e-5f && w.y >= -1e-5f && w.z >= -1e-5f)
            return w.x * a.y + w.y * b.y + w.z * c.y;
    }
    return std::nanf("");
}

template <class T> bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

ForestParams light_forest() {
    ForestParams p;
    p.leaves_scale = 0.02f; // 200-320 leaves a tree: the placement is what these tests check
    return p;
}

TEST(Forest, SameSeedGivesIdenticalGeometry) {
    ForestParams p = light_forest();
    p.trees = 12;
    p.hill_height = 2.0f;
    const Scene a = procedural_forest(p, 5u), b = procedural_forest(p, 5u), other = procedural_forest(p, 6u);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        const Mesh &ma = a.meshes[i], &mb = b.meshes[i];
        EXPECT_EQ(ma.name, mb.name);
        EXPECT_TRUE(same_bytes(ma.positions, mb.positions)) << ma.name;
        EXPECT_TRUE(same_bytes(ma.normals, mb.normals)) << ma.name;
        EXPECT_TRUE(same_bytes(ma.uvs, mb.uvs)) << ma.name;
        EXPECT_TRUE(same_bytes(ma.wind, mb.wind)) << ma.name;
        EXPECT_TRUE(same_bytes(ma.indices, mb.indices)) << ma.name;
    }
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (size_t i = 0; i < a.textures.size(); ++i)
        EXPECT_TRUE(same_bytes(a.textures[i].rgba, b.textures[i].rgba));
    EXPECT_NE(trunk_bases(a)[0], trunk_bases(other)[0]) << "another seed, another forest";
}

TEST(Forest, TreesAreSpacedInsideTheSquareAndMixed) {
    const ForestParams p = light_forest();
    const Scene s = procedural_forest(p, 1u);
    const std::vector<glm::vec3> bases = trunk_bases(s);
    ASSERT_EQ(bases.size(), 40u);
    int leaves = 0, maples = 0, birches = 0, pines = 0;
    for (const Mesh& m : s.meshes) {
        leaves += ends_with(m.name, "/leaves");
        maples += m.name.rfind("maple_", 0) == 0;
        birches += m.name.rfind("birch_", 0) == 0;
        pines += m.name.rfind("pine_", 0) == 0;
    }
    EXPECT_EQ(leaves, 40);
    EXPECT_GT(maples, 0);
    EXPECT_GT(birches, 0);
    EXPECT_GT(pines, 0);
    float closest = 1e30f;
    for (size_t i = 0; i < bases.size(); ++i) {
        EXPECT_LE(std::abs(bases[i].x), 0.5f * p.side) << i;
        EXPECT_LE(std::abs(bases[i].z), 0.5f * p.side) << i;
        EXPECT_EQ(bases[i].y, 0.0f) << i;
        for (size_t j = 0; j < i; ++j)
            closest = std::min(closest, glm::length(glm::vec2(bases[i].x - bases[j].x, bases[i].z - bases[j].z)));
    }
    EXPECT_GE(closest, p.min_spacing - 1e-3f);
    std::printf("closest trunks %.2f m apart (min_spacing %.1f)\n", closest, p.min_spacing);
}

TEST(Forest, FlatGroundMeshComesFirstAndIsItsOwnGround) {
    const ForestParams p = light_forest();
    const Scene s = procedural_forest(p, 1u);
    const Mesh& ground = s.meshes[0];
    ASSERT_EQ(ground.name, "ground");
    EXPECT_TRUE(ground.receives);
    EXPECT_EQ(ground.indices.size() / 3, 150u * 150u * 2u); // 1 m cells
    Bounds b;
    for (const glm::vec3& q : ground.positions)
        b.extend(q);
    EXPECT_EQ(b.min, glm::vec3(-75.0f, 0.0f, -75.0f));
    EXPECT_EQ(b.max, glm::vec3(75.0f, 0.0f, 75.0f));
    for (const glm::vec3& n : ground.normals)
        ASSERT_EQ(n, glm::vec3(0, 1, 0));
    EXPECT_EQ(test::coverage_xz(ground, 10.3f, -20.6f), 1);
    EXPECT_EQ(s.textures[s.materials[ground.material].base_color_texture].name, "lawn");
    EXPECT_TRUE(has_own_ground(s));
}

TEST(Forest, TreesStandOnTheHills) {
    ForestParams p = light_forest();
    p.trees = 20;
    p.side = 100.0f;
    p.hill_height = 4.0f;
    const Scene s = procedural_forest(p, 3u);
    const Mesh& ground = s.meshes[0];
    Bounds b;
    for (const glm::vec3& q : ground.positions)
        b.extend(q);
    EXPECT_EQ(b.min.y, 0.0f);
    EXPECT_NEAR(b.max.y, 4.0f, 1e-5f);
    float highest = 0.0f;
    for (const glm::vec3& base : trunk_bases(s)) {
        EXPECT_NEAR(base.y, ground_height(ground, base.x, base.z), 1e-3f) << base.x << ", " << base.z;
        highest = std::max(highest, base.y);
    }
    EXPECT_GT(highest, 0.5f) << "some tree stands on a hill";
    EXPECT_TRUE(has_own_ground(s));
}

TEST(Forest, RejectsWhatItCannotBuild) {
    auto message = [](const ForestParams& p) {
        try {
            procedural_forest(p, 1u);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ForestParams p = light_forest();
    p.trees = -1;
    EXPECT_NE(message(p).find("trees = -1"), std::string::npos) << message(p);
    p = light_forest();
    p.side = 30.0f;
    p.trees = 100;
    EXPECT_NE(message(p).find("do not fit"), std::string::npos) << message(p);
    p = light_forest();
    p.side = 4.0f;
    EXPECT_NE(message(p).find("no room"), std::string::npos) << message(p);
    p = light_forest();
    p.cell_size = 0.0f;
    EXPECT_NE(message(p).find("cell_size"), std::string::npos) << message(p);
    p = light_forest();
    p.cell_size = 0.1f; // 1500 cells a side
    EXPECT_NE(message(p).find("cells a side"), std::string::npos) << message(p);
    p = light_forest();
    p.hill_height = -1.0f;
    EXPECT_NE(message(p).find("hill_height"), std::string::npos) << message(p);
    p = light_forest();
    p.leaves_scale = std::nanf("");
    EXPECT_NE(message(p).find("leaves_scale"), std::string::npos) << message(p);
}

TEST(Forest, DefaultForestFitsTheBudget) {
    const auto start = std::chrono::steady_clock::now();
    const Scene s = builtin_scene("forest");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("default forest: %zu meshes, %zu triangles (ground %zu), built in %.2f s\n", s.meshes.size(),
                s.triangle_count(), s.meshes[0].indices.size() / 3, seconds);
    EXPECT_EQ(trunk_bases(s).size(), 40u);
    EXPECT_GE(s.triangle_count(), 1000000u);
    EXPECT_LE(s.triangle_count(), 2000000u);
    EXPECT_LT(seconds, 10.0);
    const auto ground_start = std::chrono::steady_clock::now();
    EXPECT_TRUE(has_own_ground(s));
    std::printf("has_own_ground: %.3f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - ground_start).count());
}

TEST(Glade, TwoDenseTreesSixToEightMetresApart) {
    const Scene s = procedural_glade(1u);
    ASSERT_EQ(s.meshes.size(), 5u);
    EXPECT_EQ(s.meshes[0].name, "ground");
    EXPECT_EQ(s.meshes[1].name, "maple/wood");
    EXPECT_EQ(s.meshes[2].name, "maple/leaves");
    EXPECT_EQ(s.meshes[3].name, "birch/wood");
    EXPECT_EQ(s.meshes[4].name, "birch/leaves");
    EXPECT_EQ(s.meshes[2].indices.size() / 6, 16000u);
    EXPECT_EQ(s.meshes[4].indices.size() / 6, 16000u);
    const std::vector<glm::vec3> bases = trunk_bases(s);
    const float apart = glm::length(bases[1] - bases[0]);
    EXPECT_GE(apart, 6.0f);
    EXPECT_LE(apart, 8.0f);
    EXPECT_NEAR(glm::length(bases[0] + bases[1]), 0.0f, 1e-3f) << "centred on the origin";
    EXPECT_EQ(s.meshes[0].indices.size() / 3, 40u * 40u * 2u);
    EXPECT_TRUE(has_own_ground(s));
}

TEST(Glade, SavesAsGlbAndKeepsItsGround) {
    const Scene s = procedural_glade(2u);
    const std::string path = (test::temp_dir() / "glade.glb").string();
    save_gltf(s, path);
    const Scene back = load_gltf(path);
    EXPECT_EQ(back.triangle_count(), s.triangle_count());
    EXPECT_TRUE(has_own_ground(back));
}

TEST(BuiltinScene, KnowsGardenForestAndGlade) {
    EXPECT_EQ(builtin_scene("garden").triangle_count(), sample_garden().triangle_count());
    EXPECT_EQ(builtin_scene("glade").triangle_count(), procedural_glade(1u).triangle_count());
    try {
        builtin_scene("jungle");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "built-in scene 'jungle' unknown (garden, forest, forest:TREES,SIDE, glade)");
    }
    for (const char* bad : {"forest:", "forest:100", "forest:100,0", "forest:-1,50", "forest:10,50m"})
        try {
            builtin_scene(bad);
            FAIL() << bad << ": no error";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("want forest:TREES,SIDE"), std::string::npos) << e.what();
        }
}

TEST(InstancedForest, StoresEachSpeciesOnceAndATransformPerTree) {
    ForestParams p = sized_forest(2000, 450.0f);
    p.leaves_scale = 0.05f; // light trees: the test is about placement
    const Scene s = procedural_forest(p, 3u);
    // The ground, then wood and leaves of each of the four species.
    ASSERT_EQ(s.meshes.size(), 1u + 2u * 4u);
    EXPECT_TRUE(s.meshes[0].instances.empty());
    size_t trees = 0;
    for (size_t m = 1; m < s.meshes.size(); m += 2) {
        const Mesh& wood = s.meshes[m];
        const Mesh& leaves = s.meshes[m + 1];
        ASSERT_FALSE(wood.instances.empty()) << wood.name;
        EXPECT_EQ(wood.instances.size(), leaves.instances.size());
        EXPECT_NE(wood.name.find("_species"), std::string::npos) << wood.name;
        trees += wood.instances.size();
    }
    EXPECT_EQ(trees, 2000u);
    // No two trunks closer than the spacing; every trunk on the ground, upright, scaled 0.85-1.15.
    std::vector<glm::vec3> trunks;
    for (size_t m = 1; m < s.meshes.size(); m += 2)
        for (const Instance& at : s.meshes[m].instances) {
            trunks.push_back(at.translation());
            const glm::mat3 linear(at.matrix());
            const float scale = glm::length(linear[1]);
            EXPECT_GE(scale, 0.85f - 1e-4f);
            EXPECT_LE(scale, 1.15f + 1e-4f);
            EXPECT_NEAR(glm::dot(linear[1] / scale, glm::vec3(0, 1, 0)), 1.0f, 1e-5f);
            EXPECT_NEAR(at.translation().y, 0.0f, 1e-6f);
        }
    float closest = 1e30f;
    for (size_t i = 0; i < trunks.size(); ++i)
        for (size_t j = i + 1; j < trunks.size(); ++j)
            closest = std::min(closest, glm::distance(trunks[i], trunks[j]));
    EXPECT_GE(closest, p.min_spacing);
    // Memory grows with the species, not the trees: the stored triangles are four trees'.
    size_t stored = 0;
    for (const Mesh& m : s.meshes)
        stored += m.indices.size() / 3;
    EXPECT_LT(stored * 100, s.triangle_count());
}

TEST(InstancedForest, TenThousandTreesOverAKilometre) {
    ForestParams p = sized_forest(10000, 1000.0f);
    p.leaves_scale = 0.05f;
    const Scene s = procedural_forest(p, 1u);
    size_t trees = 0;
    for (const Mesh& m : s.meshes)
        if (m.name.size() > 5 && m.name.compare(m.name.size() - 5, 5, "/wood") == 0) trees += m.instances.size();
    EXPECT_EQ(trees, 10000u);
    const Bounds b = s.caster_bounds();
    EXPECT_GT(b.max.x - b.min.x, 950.0f);
}

} // namespace
} // namespace kmr::scene
