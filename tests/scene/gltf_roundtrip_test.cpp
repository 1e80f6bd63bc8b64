// save_gltf -> load_gltf keeps everything a Scene holds.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/gltf.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <gtest/gtest.h>

namespace kmr::scene {
namespace {

void expect_same_scene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.triangle_count(), b.triangle_count());
    const Bounds ba = a.caster_bounds(), bb = b.caster_bounds();
    EXPECT_EQ(ba.min, bb.min);
    EXPECT_EQ(ba.max, bb.max);
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t i = 0; i < a.materials.size(); ++i) {
        const Material &ma = a.materials[i], &mb = b.materials[i];
        EXPECT_EQ(ma.name, mb.name);
        EXPECT_EQ(ma.alpha_mode, mb.alpha_mode) << ma.name;
        EXPECT_FLOAT_EQ(ma.alpha_cutoff, mb.alpha_cutoff);
        EXPECT_EQ(ma.base_color_factor, mb.base_color_factor);
        EXPECT_EQ(ma.base_color_texture, mb.base_color_texture);
        EXPECT_EQ(ma.double_sided, mb.double_sided);
    }
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (size_t i = 0; i < a.textures.size(); ++i) {
        EXPECT_EQ(a.textures[i].width, b.textures[i].width);
        EXPECT_EQ(a.textures[i].height, b.textures[i].height);
        EXPECT_EQ(a.textures[i].name, b.textures[i].name);
        EXPECT_TRUE(a.textures[i].rgba == b.textures[i].rgba) << "PNG is lossless";
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        const Mesh &ma = a.meshes[i], &mb = b.meshes[i];
        EXPECT_EQ(ma.name, mb.name);
        EXPECT_EQ(ma.material, mb.material);
        EXPECT_EQ(ma.casts, mb.casts);
        EXPECT_EQ(ma.receives, mb.receives);
        EXPECT_TRUE(ma.positions == mb.positions) << ma.name;
        EXPECT_TRUE(ma.uvs == mb.uvs) << ma.name;
        EXPECT_TRUE(ma.indices == mb.indices) << ma.name;
        ASSERT_EQ(ma.normals.size(), mb.normals.size());
        for (size_t v = 0; v < ma.normals.size(); ++v)
            ASSERT_LT(glm::length(ma.normals[v] - mb.normals[v]), 1e-6f) << ma.name << " " << v;
        ASSERT_EQ(ma.wind.size(), mb.wind.size());
        for (size_t v = 0; v < ma.wind.size(); ++v) {
            ASSERT_EQ(ma.wind[v].pivot, mb.wind[v].pivot);
            ASSERT_EQ(ma.wind[v].branch_weight, mb.wind[v].branch_weight);
            ASSERT_EQ(ma.wind[v].flutter_weight, mb.wind[v].flutter_weight);
            ASSERT_EQ(ma.wind[v].phase, mb.wind[v].phase);
        }
    }
}

class GltfRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfRoundTrip, ProceduralTree) {
    Scene tree = procedural_tree(tree_preset("maple"), 7u);
    tree.meshes[0].receives = false; // extras must survive too
    const std::string path = (test::temp_dir() / (std::string("maple") + GetParam())).string();
    save_gltf(tree, path);
    std::vector<std::string> warnings;
    const Scene loaded = load_gltf(path, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    expect_same_scene(tree, loaded);
}

TEST_P(GltfRoundTrip, GardenWithSeveralTextures) {
    const Scene garden = sample_garden();
    const std::string path = (test::temp_dir() / (std::string("garden") + GetParam())).string();
    save_gltf(garden, path);
    expect_same_scene(garden, load_gltf(path));
}

TEST_P(GltfRoundTrip, InstancedForestKeepsItsPlacements) {
    ForestParams p = sized_forest(300, 200.0f);
    p.leaves_scale = 0.02f;
    Scene forest = procedural_forest(p, 5u);
    // One sheared placement: that mesh falls back to node instancing (a matrix per node).
    forest.meshes[1].instances[0].rows[0].y += 0.25f;
    const std::string path = (test::temp_dir() / (std::string("forest") + GetParam())).string();
    save_gltf(forest, path);
    const Scene loaded = load_gltf(path);
    ASSERT_EQ(loaded.meshes.size(), forest.meshes.size());
    for (size_t m = 0; m < forest.meshes.size(); ++m) {
        const Mesh &a = forest.meshes[m], &b = loaded.meshes[m];
        ASSERT_EQ(a.instances.size(), b.instances.size()) << a.name;
        for (size_t k = 0; k < a.instances.size(); ++k)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c)
                    ASSERT_NEAR(a.instances[k].rows[r][c], b.instances[k].rows[r][c],
                                2e-5f * (1.0f + std::abs(a.instances[k].rows[r][c])))
                        << a.name << " instance " << k;
    }
    EXPECT_EQ(forest.triangle_count(), loaded.triangle_count());
}

INSTANTIATE_TEST_SUITE_P(Formats, GltfRoundTrip, ::testing::Values(".glb", ".gltf"),
                         [](const auto& param_info) { return std::string(param_info.param + 1); });

TEST(GltfSave, RejectsBadExtensionAndInconsistentScenes) {
    const auto dir = test::temp_dir();
    EXPECT_THROW(save_gltf(ground_plane(1.0f), (dir / "ground.obj").string()), InputError);
    Scene broken = ground_plane(1.0f);
    broken.meshes[0].indices.push_back(99);
    broken.meshes[0].indices.push_back(0);
    broken.meshes[0].indices.push_back(1);
    EXPECT_THROW(save_gltf(broken, (dir / "broken.glb").string()), InputError);
}

} // namespace
} // namespace kmr::scene
