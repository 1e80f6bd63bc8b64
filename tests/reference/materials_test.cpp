// Transmittance through OPAQUE, MASK and BLEND surfaces, against exact answers.
#include "komorebi/base/error.hpp"
#include "komorebi/reference/reference.hpp"
#include "plates.hpp"

#include <gtest/gtest.h>

namespace {

using kmr::reference::Options;
using kmr::reference::ReferenceScene;
using kmr::scene::AlphaMode;
using kmr::test::add_material;
using kmr::test::add_quad;

const glm::dvec3 kUp{0, 1, 0};

TEST(Transmittance, OpenSky) {
    const ReferenceScene rs(kmr::scene::Scene{});
    EXPECT_EQ(rs.transmittance({0, 0, 0}, kUp), 1.0f);
    // V is exactly 1 under an open sky, for every shape.
    const auto frame = kmr::sun::make_sun_frame(37, 211);
    EXPECT_EQ(rs.visibility({0, 0, 0}, kmr::sun::Shape::disk(), frame, Options{}), 1.0);
    kmr::sun::ShapeDesc d;
    d.kind = kmr::sun::ShapeKind::LimbDarkened;
    d.limb_u = 0.7;
    EXPECT_EQ(rs.visibility({0, 0, 0}, kmr::sun::Shape::create(d), frame, Options{}), 1.0);
}

TEST(Transmittance, OpaqueBlocksBothFaces) {
    kmr::scene::Scene s;
    add_quad(s, -1, -1, 1, 1, 2.0, add_material(s, AlphaMode::Opaque));
    const ReferenceScene rs(s);
    EXPECT_EQ(rs.transmittance({0, 0, 0}, kUp), 0.0f);
    EXPECT_EQ(rs.transmittance({0, 5, 0}, -kUp), 0.0f); // from above: the other face
    EXPECT_EQ(rs.transmittance({3, 0, 0}, kUp), 1.0f);  // beside the plate
    EXPECT_EQ(rs.transmittance({0, 3, 0}, kUp), 1.0f);  // above it, looking away
}

TEST(Transmittance, NonCastingMeshIsIgnored) {
    kmr::scene::Scene s;
    add_quad(s, -1, -1, 1, 1, 2.0, add_material(s, AlphaMode::Opaque));
    s.meshes[0].casts = false;
    EXPECT_EQ(ReferenceScene(s).transmittance({0, 0, 0}, kUp), 1.0f);
}

TEST(Transmittance, BlendMultipliesEverySurface) {
    kmr::scene::Scene s;
    const uint32_t glass = add_material(s, AlphaMode::Blend, 0.3f);
    add_quad(s, -1, -1, 1, 1, 2.0, glass);
    const ReferenceScene one(s);
    // (0, 0) lies on the quad's diagonal: both triangles are hit, one surface is crossed.
    EXPECT_NEAR(one.transmittance({0, 0, 0}, kUp), 0.7f, 1e-6);
    EXPECT_NEAR(one.transmittance({0.3, 0, -0.6}, kUp), 0.7f, 1e-6);
    EXPECT_NEAR(one.transmittance({-1, 0, -1}, kUp), 0.7f, 1e-6); // a corner vertex
    const auto frame = kmr::sun::make_sun_frame(90, 0);
    EXPECT_NEAR(one.visibility({0, 0, 0}, kmr::sun::Shape::disk(), frame, Options{}), 0.7, 1e-6);

    add_quad(s, -1, -1, 1, 1, 3.0, glass);
    add_quad(s, -1, -1, 1, 1, 4.0, add_material(s, AlphaMode::Blend, 0.5f));
    EXPECT_NEAR(ReferenceScene(s).transmittance({0, 0, 0}, kUp), 0.7f * 0.7f * 0.5f, 1e-6);
    // Order does not matter: the same stack seen from above.
    EXPECT_NEAR(ReferenceScene(s).transmittance({0, 9, 0}, -kUp), 0.245f, 1e-6);

    add_quad(s, -1, -1, 1, 1, 5.0, add_material(s, AlphaMode::Opaque));
    EXPECT_EQ(ReferenceScene(s).transmittance({0, 0, 0}, kUp), 0.0f);

    kmr::scene::Scene full;
    add_quad(full, -1, -1, 1, 1, 1.0, add_material(full, AlphaMode::Blend, 1.0f));
    EXPECT_EQ(ReferenceScene(full).transmittance({0, 0, 0}, kUp), 0.0f);
}

// 2x2 RGBA texture: only texel (column 1, row 0) is opaque. glTF uv (0, 0) = first texel.
kmr::scene::Texture one_opaque_texel() {
    kmr::scene::Texture t;
    t.width = 2;
    t.height = 2;
    t.rgba.assign(16, 255);
    for (int i = 0; i < 4; ++i)
        t.rgba[4 * i + 3] = 0;
    t.rgba[4 * 1 + 3] = 255;
    return t;
}

TEST(Transmittance, MaskCutsOutByTextureAlpha) {
    kmr::scene::Scene s;
    s.textures.push_back(one_opaque_texel());
    add_quad(s, 0, 0, 1, 1, 0.5, add_material(s, AlphaMode::Mask, 1.0f, 0));
    const ReferenceScene rs(s);
    // The quad maps u = x and v = z: the opaque texel covers x in (0.5, 1), z in (0, 0.5).
    EXPECT_EQ(rs.transmittance({0.75, 0, 0.25}, kUp), 0.0f);
    EXPECT_EQ(rs.transmittance({0.25, 0, 0.25}, kUp), 1.0f);
    EXPECT_EQ(rs.transmittance({0.25, 0, 0.75}, kUp), 1.0f);
    EXPECT_EQ(rs.transmittance({0.75, 0, 0.75}, kUp), 1.0f);
}

TEST(Transmittance, MaskUsesFactorAndCutoff) {
    kmr::scene::Scene s;
    s.textures.push_back(one_opaque_texel());
    // Texture alpha 1 x factor 0.4 < cutoff 0.5: the whole quad is cut out.
    add_quad(s, 0, 0, 1, 1, 0.5, add_material(s, AlphaMode::Mask, 0.4f, 0));
    EXPECT_EQ(ReferenceScene(s).transmittance({0.75, 0, 0.25}, kUp), 1.0f);
    // Cutoff 0.3: it casts again.
    s.materials[0].alpha_cutoff = 0.3f;
    EXPECT_EQ(ReferenceScene(s).transmittance({0.75, 0, 0.25}, kUp), 0.0f);
    // No texture: the factor decides for the whole surface.
    kmr::scene::Scene f;
    add_quad(f, 0, 0, 1, 1, 0.5, add_material(f, AlphaMode::Mask, 0.6f));
    EXPECT_EQ(ReferenceScene(f).transmittance({0.1, 0, 0.9}, kUp), 0.0f);
}

TEST(Transmittance, MaskTextureRepeats) {
    kmr::scene::Scene s;
    s.textures.push_back(one_opaque_texel());
    add_quad(s, 0, 0, 2, 2, 0.5, add_material(s, AlphaMode::Mask, 1.0f, 0));
    for (auto& uv : s.meshes[0].uvs)
        uv *= 2.0f; // two repeats each way over 2 m
    const ReferenceScene rs(s);
    for (double ox : {0.0, 1.0})
        for (double oz : {0.0, 1.0}) {
            EXPECT_EQ(rs.transmittance({ox + 0.75, 0, oz + 0.25}, kUp), 0.0f);
            EXPECT_EQ(rs.transmittance({ox + 0.25, 0, oz + 0.25}, kUp), 1.0f);
        }
}

TEST(ReferenceScene, RejectsBrokenMeshes) {
    kmr::scene::Scene s;
    add_quad(s, 0, 0, 1, 1, 1, add_material(s, AlphaMode::Opaque));
    s.meshes[0].indices[2] = 9;
    EXPECT_THROW(ReferenceScene{s}, kmr::InputError);
    s.meshes[0].indices[2] = 2;
    s.meshes[0].material = 4;
    EXPECT_THROW(ReferenceScene{s}, kmr::InputError);
}

} // namespace
