// has_own_ground and add_ground_plane.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/ground.hpp"
#include "komorebi/scene/procedural.hpp"

#include <gtest/gtest.h>

namespace kmr::scene {
namespace {

Scene maple() {
    return procedural_tree(tree_preset("maple"), 1u, {-3.0f, 0.0f, -2.0f});
}

TEST(OwnGround, LoneTreeHasNone) {
    EXPECT_FALSE(has_own_ground(maple())) << "its leaf cards are the lowest surface, but metres up";
    EXPECT_FALSE(has_own_ground(procedural_tree(tree_preset("pine"), 3u)));
}

TEST(OwnGround, GardenHasIt) {
    EXPECT_TRUE(has_own_ground(sample_garden()));
}

TEST(OwnGround, SmallOrRaisedOrNonReceivingSurfacesAreNot) {
    Scene patch = maple();
    patch.append(ground_plane(0.5f)); // 1 m2 under a 5 m crown
    EXPECT_FALSE(has_own_ground(patch));
    EXPECT_FALSE(has_own_ground(pinhole_plate(2.0f, 1.0f, Hole{})));
    EXPECT_TRUE(has_own_ground(pinhole_plate(0.2f, 1.0f, Hole{})));
    Scene unlit = ground_plane(10.0f);
    unlit.meshes[0].receives = false;
    unlit.append(maple());
    EXPECT_FALSE(has_own_ground(unlit));
    EXPECT_FALSE(has_own_ground(Scene{}));
}

TEST(OwnGround, AddGroundPlaneGivesIt) {
    Scene s = maple();
    const Bounds tree = s.bounds();
    add_ground_plane(s, 5.0f);
    EXPECT_TRUE(has_own_ground(s));
    const Mesh& ground = s.meshes.back();
    EXPECT_EQ(ground.name, "ground");
    EXPECT_TRUE(ground.receives);
    Bounds b;
    for (const glm::vec3& p : ground.positions)
        b.extend(p);
    EXPECT_EQ(b.min.y, 0.0f);
    EXPECT_EQ(b.max.y, 0.0f);
    EXPECT_LE(b.min.x, tree.min.x - 5.0f + 1e-4f);
    EXPECT_LE(b.min.z, tree.min.z - 5.0f + 1e-4f);
    EXPECT_GE(b.max.x, tree.max.x + 5.0f - 1e-4f);
    EXPECT_GE(b.max.z, tree.max.z + 5.0f - 1e-4f);
    EXPECT_EQ(ground.uvs[0], glm::vec2(ground.positions[0].x, ground.positions[0].z));
}

TEST(OwnGround, AddGroundPlaneRejectsBadInput) {
    Scene empty;
    EXPECT_THROW(add_ground_plane(empty), InputError);
    Scene s = maple();
    EXPECT_THROW(add_ground_plane(s, -1.0f), InputError);
    EXPECT_THROW(add_ground_plane(s, std::nanf("")), InputError);
}

} // namespace
} // namespace kmr::scene
