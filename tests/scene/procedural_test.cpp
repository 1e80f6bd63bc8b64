// Procedural plates, trees and the garden: geometry checked against what was asked for.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace kmr::scene {
namespace {

using test::coverage_xz;

double area_xz(const Mesh& m) {
    double a = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 p = m.positions[m.indices[t]], q = m.positions[m.indices[t + 1]],
                        r = m.positions[m.indices[t + 2]];
        // Signed: positive for counter-clockwise seen from +Y (-Z is north, so it is
        // (q - p) x (r - p) projected on +Y).
        a += 0.5 * ((q.z - p.z) * (r.x - p.x) - (q.x - p.x) * (r.z - p.z));
    }
    return a;
}

TEST(PinholePlate, SquareHoleIsExactlyOpen) {
    const Hole hole{HoleShape::Square, 0.04f, 0.1f, -0.05f};
    const Scene s = pinhole_plate(2.0f, 0.5f, hole);
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    for (const glm::vec3& p : m.positions)
        EXPECT_EQ(p.y, 2.0f);
    for (const glm::vec3& n : m.normals)
        EXPECT_EQ(n, glm::vec3(0, 1, 0));
    EXPECT_EQ(coverage_xz(m, 0.1f, -0.05f), 0);                     // hole centre
    EXPECT_EQ(coverage_xz(m, 0.1f + 0.0199f, -0.05f + 0.0199f), 0); // inside, near a corner
    EXPECT_EQ(coverage_xz(m, 0.1f + 0.0201f, -0.05f), 1);           // just east of it
    EXPECT_EQ(coverage_xz(m, 0.1f, -0.05f - 0.0201f), 1);           // just north of it
    EXPECT_EQ(coverage_xz(m, -0.4f, 0.45f), 1);
    EXPECT_EQ(coverage_xz(m, 0.6f, 0.0f), 0);         // off the plate
    EXPECT_NEAR(area_xz(m), 1.0 - 0.04 * 0.04, 1e-6); // positive: every triangle faces up
}

TEST(PinholePlate, CircleHoleIsOpenAndEverythingElseCoveredOnce) {
    const float d = 0.03f, cx = -0.2f, cz = 0.15f, r = d / 2;
    const Scene s = pinhole_plate(5.0f, 0.5f, Hole{HoleShape::Circle, d, cx, cz});
    const Mesh& m = s.meshes[0];
    const float apothem = r * std::cos(3.14159265f / 64); // the 64-gon's inner radius
    for (int k = 0; k < 32; ++k) {
        const float a = 0.1963f * static_cast<float>(k) + 0.05f;
        EXPECT_EQ(coverage_xz(m, cx + 0.999f * apothem * std::cos(a), cz + 0.999f * apothem * std::sin(a)), 0) << k;
        EXPECT_EQ(coverage_xz(m, cx + 1.01f * r * std::cos(a), cz + 1.01f * r * std::sin(a)), 1) << k;
    }
    EXPECT_EQ(coverage_xz(m, cx, cz), 0);
    // No overlaps or cracks on a coarse grid off the triangle edges.
    for (float x = -0.4937f; x < 0.5f; x += 0.0731f)
        for (float z = -0.4911f; z < 0.5f; z += 0.0693f)
            if (std::hypot(x - cx, z - cz) > r * 1.01f) {
                EXPECT_EQ(coverage_xz(m, x, z), 1) << x << " " << z;
            }
    const double polygon = 0.5 * 64 * r * r * std::sin(2 * 3.14159265358979 / 64);
    EXPECT_NEAR(area_xz(m), 1.0 - polygon, 1e-5);
}

TEST(PinholePlate, HoleOutsideThePlateIsAnInputError) {
    EXPECT_THROW(pinhole_plate(1.0f, 0.1f, Hole{HoleShape::Circle, 0.05f, 0.09f, 0.0f}), InputError);
}

TEST(StackedPlates, TwoPlatesWithTheirOwnHoles) {
    const Hole lower{HoleShape::Circle, 0.02f, 0.0f, 0.0f}, upper{HoleShape::Square, 0.02f, 0.3f, 0.0f};
    const Scene s = stacked_plates(2.0f, 5.0f, lower, upper);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].positions[0].y, 2.0f);
    EXPECT_EQ(s.meshes[1].positions[0].y, 5.0f);
    EXPECT_EQ(coverage_xz(s.meshes[0], 0.0f, 0.0f), 0);
    EXPECT_EQ(coverage_xz(s.meshes[0], 0.3f, 0.0f), 1);
    EXPECT_EQ(coverage_xz(s.meshes[1], 0.3f, 0.0f), 0);
    EXPECT_EQ(coverage_xz(s.meshes[1], 0.0f, 0.0f), 1);
    EXPECT_EQ(s.meshes[1].material, 1u);
}

TEST(RandomMaskPlate, OpenFractionIsExactAndSeeded) {
    const float cell = 0.01f;
    const Scene a = random_mask_plate(3.0f, 0.5f, 0.3f, cell, 42u);
    const Scene b = random_mask_plate(3.0f, 0.5f, 0.3f, cell, 42u);
    const Scene c = random_mask_plate(3.0f, 0.5f, 0.3f, cell, 43u);
    EXPECT_TRUE(a.meshes[0].positions == b.meshes[0].positions);
    EXPECT_FALSE(a.meshes[0].positions == c.meshes[0].positions);
    EXPECT_NEAR(area_xz(a.meshes[0]), 0.7, 1e-4); // 100 x 100 cells, 3000 open
    // Sample a point inside every cell (off the quads' diagonals): opaque cells are
    // covered once, open ones not at all.
    int open = 0;
    for (int j = 0; j < 100; j += 3)
        for (int i = 0; i < 100; ++i) {
            const int n = coverage_xz(a.meshes[0], -0.5f + cell * (static_cast<float>(i) + 0.3137f),
                                      -0.5f + cell * (static_cast<float>(j) + 0.4519f));
            ASSERT_LE(n, 1);
            open += n == 0;
        }
    EXPECT_NEAR(open / 3400.0, 0.3, 0.04);
}

TEST(ProceduralTree, PresetsHaveRealisticSizeAndThousandsOfLeaves) {
    for (const char* name : {"maple", "birch", "pine"}) {
        SCOPED_TRACE(name);
        const TreeParams p = tree_preset(name);
        const glm::vec3 base(3.0f, 0.0f, -4.0f);
        const Scene s = procedural_tree(p, 11u, base);
        ASSERT_EQ(s.meshes.size(), 2u);
        const Bounds b = s.caster_bounds();
        EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);
        EXPECT_GE(b.max.y, 6.0f);
        EXPECT_LE(b.max.y, 12.0f);
        EXPECT_LT(std::abs(0.5f * (b.min.x + b.max.x) - base.x), 1.0f);
        const Mesh& leaves = s.meshes[1];
        const Material& mat = s.materials[leaves.material];
        EXPECT_EQ(mat.alpha_mode, AlphaMode::Mask);
        ASSERT_GE(mat.base_color_texture, 0);
        EXPECT_EQ(s.materials[s.meshes[0].material].alpha_mode, AlphaMode::Opaque);
        const size_t n_leaves = leaves.positions.size() / 4;
        EXPECT_GE(n_leaves, 2000u);
        EXPECT_LE(n_leaves, 20000u);
        EXPECT_EQ(leaves.indices.size(), n_leaves * 6);
        for (size_t k = 0; k < n_leaves; ++k) {
            const glm::vec3* q = &leaves.positions[4 * k];
            const float length = glm::length(q[3] - q[0]), width = glm::length(q[1] - q[0]);
            ASSERT_GE(length, 0.04f - 1e-5f) << k;
            ASSERT_LE(length, 0.10f + 1e-5f) << k;
            ASSERT_LE(width, length + 1e-5f) << k;
            ASSERT_GT(glm::dot(leaves.normals[4 * k], glm::vec3(0, 1, 0)), 0.0f) << "leaves face up";
        }
    }
}

TEST(ProceduralTree, AnEmptyShellIsAnInputError) {
    TreeParams p = tree_preset("maple");
    p.shell = 0.0f; // no volume to draw shoots from
    EXPECT_THROW(procedural_tree(p, 1u), InputError);
    p.shell = 1.0f;
    p.clump_radius = -0.1f;
    EXPECT_THROW(procedural_tree(p, 1u), InputError);
}

// A shoot's leaves hang within clump_radius of its point: with one shoot per 6 leaves, each
// run of 6 petioles lies within a ball of that radius (diameter 2 r apart at most).
TEST(ProceduralTree, ShootsClumpTheirLeaves) {
    TreeParams p = tree_preset("maple");
    p.leaves = 600;
    const Scene s = procedural_tree(p, 4u);
    const Mesh& leaves = s.meshes[1];
    double spread = 0.0;
    for (size_t k = 0; k + 1 < size_t(p.leaves); ++k) {
        const glm::vec3 a = leaves.positions[4 * k], b = leaves.positions[4 * (k + 1)];
        const glm::vec3 pa = 0.5f * (a + leaves.positions[4 * k + 1]),
                        pb = 0.5f * (b + leaves.positions[4 * (k + 1) + 1]);
        if ((k + 1) % size_t(p.clump) != 0) spread = std::max(spread, double(glm::length(pa - pb)));
    }
    EXPECT_LE(spread, 2.0 * p.clump_radius + 1e-4);
    EXPECT_GT(spread, 0.5 * p.clump_radius) << "the leaves of a shoot are not all at one point";
}

TEST(ProceduralTree, SameSeedSameTreeOtherSeedOtherTree) {
    const TreeParams p = tree_preset("birch");
    const Scene a = procedural_tree(p, 5u), b = procedural_tree(p, 5u), c = procedural_tree(p, 6u);
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        ASSERT_EQ(a.meshes[i].positions.size(), b.meshes[i].positions.size());
        EXPECT_EQ(std::memcmp(a.meshes[i].positions.data(), b.meshes[i].positions.data(),
                              a.meshes[i].positions.size() * sizeof(glm::vec3)),
                  0);
        EXPECT_EQ(
            std::memcmp(a.meshes[i].wind.data(), b.meshes[i].wind.data(), a.meshes[i].wind.size() * sizeof(WindVertex)),
            0);
    }
    EXPECT_FALSE(a.meshes[1].positions == c.meshes[1].positions);
}

TEST(ProceduralTree, WindDataOnEveryVertex) {
    const Scene s = procedural_tree(tree_preset("maple"), 3u);
    for (const Mesh& m : s.meshes) {
        ASSERT_EQ(m.wind.size(), m.positions.size()) << m.name;
        for (const WindVertex& w : m.wind) {
            ASSERT_GE(w.branch_weight, 0.0f);
            ASSERT_LE(w.branch_weight, 1.0f);
            ASSERT_GE(w.phase, 0.0f);
            ASSERT_LT(w.phase, 1.0f);
        }
    }
    EXPECT_EQ(s.meshes[0].wind[0].branch_weight, 0.0f); // the trunk base does not move
    const Mesh& leaves = s.meshes[1];
    for (size_t k = 0; k < leaves.positions.size() / 4; k += 97) {
        EXPECT_EQ(leaves.wind[4 * k].flutter_weight, 0.0f);     // petiole
        EXPECT_EQ(leaves.wind[4 * k + 2].flutter_weight, 1.0f); // tip
        EXPECT_EQ(leaves.wind[4 * k].phase, leaves.wind[4 * k + 3].phase);
        EXPECT_GT(leaves.wind[4 * k].branch_weight, 0.15f); // more than the trunk top
    }
}

TEST(LeafTexture, AlphaIsASilhouette) {
    for (LeafShape shape : {LeafShape::Lobed, LeafShape::Ovate, LeafShape::Needles}) {
        const Texture t = leaf_texture(shape, 64);
        ASSERT_EQ(t.rgba.size(), 64u * 64u * 4u);
        size_t opaque = 0;
        for (size_t i = 3; i < t.rgba.size(); i += 4)
            opaque += t.rgba[i] >= 128;
        const double f = static_cast<double>(opaque) / (64 * 64);
        std::printf("%s: %.2f opaque\n", t.name.c_str(), f);
        EXPECT_GT(f, 0.1) << t.name;
        EXPECT_LT(f, 0.8) << t.name;
        EXPECT_EQ(t.rgba[3], 0) << t.name << ": corners are transparent";
    }
}

TEST(Garden, FitsTheTriangleBudgetAndHasReceivers) {
    const Scene g = sample_garden();
    EXPECT_LE(g.triangle_count(), 100000u);
    EXPECT_GE(g.triangle_count(), 30000u);
    int receivers = 0;
    for (const Mesh& m : g.meshes) {
        ASSERT_LT(m.material, g.materials.size());
        receivers += m.receives;
    }
    EXPECT_GE(receivers, 3);
    EXPECT_EQ(g.meshes[0].name, "ground");
    EXPECT_EQ(g.bounds().min.y, 0.0f);
    const Bounds casters = g.caster_bounds();
    EXPECT_LE(casters.max.y, 12.0f);
}

} // namespace
} // namespace kmr::scene
