// load_gltf on hand-written files: hierarchy, texture transform, primitive modes, errors.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/gltf.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace kmr::scene {
namespace {

using test::data_path;

void expect_near(glm::vec3 got, glm::vec3 want, float tol = 1e-5f) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

// +90 degrees about +Y maps +X to -Z; +90 degrees about +X maps +Y to +Z (right-handed).
glm::vec3 rot_y90(glm::vec3 v) {
    return {v.z, v.y, -v.x};
}
glm::vec3 rot_x90(glm::vec3 v) {
    return {v.x, -v.z, v.y};
}
glm::vec3 parent_xf(glm::vec3 p) {
    return glm::vec3(1, 2, 3) + rot_y90(2.0f * p);
}
glm::vec3 child_xf(glm::vec3 p) {
    return glm::vec3(0, 1, 0) + rot_x90(p * glm::vec3(1, 1, 3));
}

TEST(GltfLoad, NestedNodesComposeTranslationRotationScale) {
    std::vector<std::string> warnings;
    const Scene placed = load_gltf(data_path("scene_nested_nodes.gltf"), &warnings);
    EXPECT_TRUE(warnings.empty());
    // The same mesh under the parent and under the child: stored once, two instances.
    ASSERT_EQ(placed.meshes.size(), 1u);
    ASSERT_EQ(placed.meshes[0].instances.size(), 2u);
    EXPECT_EQ(placed.meshes[0].positions[1], glm::vec3(1, 0, 0)); // its own space
    const Scene s = placed.flattened();
    ASSERT_EQ(s.meshes.size(), 2u);
    const glm::vec3 local[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int i = 0; i < 3; ++i) {
        expect_near(s.meshes[0].positions[i], parent_xf(local[i]));
        expect_near(s.meshes[1].positions[i], parent_xf(child_xf(local[i])));
        expect_near(placed.meshes[0].instances[1].apply(local[i]), parent_xf(child_xf(local[i])));
    }
    expect_near(s.meshes[1].positions[2], {3, 4, 3}); // worked by hand
    // Normals follow the inverse transpose: the child's z-scale of 3 must not tilt them.
    expect_near(s.meshes[0].normals[0], {1, 0, 0});
    expect_near(s.meshes[1].normals[0], {0, -1, 0});
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(s.materials.size(), 1u); // a default material for primitives without one
    EXPECT_EQ(s.triangle_count(), 2u);
    EXPECT_EQ(placed.triangle_count(), 2u); // counted per copy
    const Bounds world = placed.bounds(), flat = s.bounds();
    expect_near(world.min, flat.min);
    expect_near(world.max, flat.max);
}

TEST(GltfLoad, MeshGpuInstancingKeepsOneMeshAndItsTransforms) {
    std::vector<std::string> warnings;
    const Scene s = load_gltf(data_path("scene_gpu_instancing.gltf"), &warnings);
    EXPECT_TRUE(warnings.empty());
    ASSERT_EQ(s.meshes.size(), 2u);
    const Mesh& tri = s.meshes[0];
    EXPECT_EQ(tri.name, "tri");
    ASSERT_EQ(tri.instances.size(), 3u);
    EXPECT_EQ(tri.positions.size(), 3u); // once, however many copies
    // node translation (0, 0, 5) times each instance's T * R * S
    expect_near(tri.instances[0].apply({1, 0, 0}), {1, 0, 5});
    expect_near(tri.instances[1].apply({1, 0, 0}), glm::vec3(10, 0, 5) + rot_y90({1, 0, 0}));
    expect_near(tri.instances[2].apply({0, 1, 0}), {0, 2, -15});
    // A mesh one node places is stored in world space, as before instancing.
    const Mesh& lone = s.meshes[1];
    EXPECT_TRUE(lone.instances.empty());
    expect_near(lone.positions[1], {101, 0, 0});
    EXPECT_EQ(s.triangle_count(), 4u);
    // Flattened copies carry the placement's rotation into their normals.
    const Scene flat = s.flattened();
    ASSERT_EQ(flat.meshes.size(), 4u);
    expect_near(flat.meshes[1].normals[0], rot_y90({0, 0, 1}));
}

TEST(GltfLoadErrors, MeshGpuInstancingWithMismatchedCounts) {
    // ROTATION with 2 instances beside TRANSLATION with 3.
    std::ifstream in(data_path("scene_gpu_instancing.gltf"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "\"count\": 3,\n   \"type\": \"VEC4\"", to = "\"count\": 2,\n   \"type\": \"VEC4\"";
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), to);
    const std::string path = ::testing::TempDir() + "mismatched_instances.gltf";
    std::ofstream(path) << text;
    try {
        load_gltf(path);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("EXT_mesh_gpu_instancing: ROTATION has 2 instances, the others 3"),
                  std::string::npos)
            << e.what();
    }
}

TEST(GltfLoadErrors, MeshGpuInstancingWithANanTranslation) {
    try {
        load_gltf(data_path("scene_gpu_instancing_nan.gltf"));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("EXT_mesh_gpu_instancing TRANSLATION: accessor 2"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("element 1 component 0 is not a finite number"), std::string::npos)
            << e.what();
    }
}

TEST(GltfLoad, KhrTextureTransformAppliedToUvs) {
    const Scene s = load_gltf(data_path("scene_texture_transform.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.alpha_mode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.5f); // glTF default
    EXPECT_TRUE(m.double_sided);
    EXPECT_FLOAT_EQ(m.base_color_factor.g, 0.6f);
    ASSERT_EQ(m.base_color_texture, 0);
    ASSERT_EQ(s.textures[0].width, 2u);
    EXPECT_EQ(s.textures[0].rgba[0], 255); // red top-left texel
    EXPECT_EQ(s.textures[0].rgba[15], 0);  // transparent last texel
    // KHR_texture_transform: uv' = T * R * S * uv with R = [cos sin; -sin cos] (rows).
    const float ox = 0.5f, oy = 0.25f, r = 1.5707963267948966f, sx = 2, sy = 3;
    const glm::vec2 file_uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 uv = file_uvs[i];
        const glm::vec2 want(ox + std::cos(r) * sx * uv.x + std::sin(r) * sy * uv.y,
                             oy - std::sin(r) * sx * uv.x + std::cos(r) * sy * uv.y);
        EXPECT_NEAR(s.meshes[0].uvs[i].x, want.x, 1e-5f) << i;
        EXPECT_NEAR(s.meshes[0].uvs[i].y, want.y, 1e-5f) << i;
    }
    EXPECT_NEAR(s.meshes[0].uvs[1].y, -1.75f, 1e-5f); // (1, 0) -> (0.5, -1.75)
}

TEST(GltfLoad, StripsAndFansBecomeListsAndLinesAreSkippedWithAWarning) {
    std::vector<std::string> warnings;
    const Scene s = load_gltf(data_path("scene_modes.gltf"), &warnings);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2})); // strip
    EXPECT_EQ(s.meshes[1].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0})); // fan
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("scene_modes.gltf: mesh 0 primitive 2: mode 1"), std::string::npos) << warnings[0];
}

/// Runs load_gltf expecting an InputError whose message contains every `parts`.
void expect_input_error(const std::string& path, std::vector<std::string> parts, const GltfLoadOptions& options = {}) {
    try {
        load_gltf(path, nullptr, options);
        ADD_FAILURE() << path << " loaded without error";
    } catch (const InputError& e) {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "'" << part << "' not in: " << e.what();
    }
}

TEST(GltfLoadErrors, MissingFile) {
    expect_input_error(data_path("scene_no_such_file.glb"), {"scene_no_such_file.glb", "not found"});
}

TEST(GltfLoadErrors, InvalidJson) {
    expect_input_error(data_path("scene_invalid_json.gltf"), {"scene_invalid_json.gltf", "invalid glTF"});
}

TEST(GltfLoadErrors, TruncatedGlb) {
    const auto dir = test::temp_dir();
    const std::string whole = (dir / "plate.glb").string();
    save_gltf(pinhole_plate(1.0f, 0.5f, Hole{}), whole);
    std::ifstream in(whole, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_GT(bytes.size(), 100u);
    for (size_t keep : {bytes.size() / 2, bytes.size() - 4, size_t(16)}) {
        const std::string cut = (dir / ("plate_cut" + std::to_string(keep) + ".glb")).string();
        std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(keep));
        expect_input_error(cut, {"plate_cut" + std::to_string(keep) + ".glb", "invalid GLB"});
    }
}

/// Writes a GLB of `json` and a BIN chunk of `bin` whose header claims `bin_claim` bytes.
std::string write_glb(const std::string& file, std::string json, const std::string& bin, uint32_t bin_claim) {
    json.resize((json.size() + 3) / 4 * 4, ' ');
    auto u32 = [](std::string& out, uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out.push_back(static_cast<char>(v >> (8 * i) & 0xff));
    };
    std::string body;
    u32(body, static_cast<uint32_t>(json.size()));
    u32(body, 0x4E4F534A); // JSON
    body += json;
    u32(body, bin_claim);
    u32(body, 0x004E4942); // BIN
    body += bin;
    std::string glb = "glTF";
    u32(glb, 2);
    u32(glb, static_cast<uint32_t>(12 + body.size()));
    glb += body;
    const std::string path = (test::temp_dir() / file).string();
    std::ofstream(path, std::ios::binary).write(glb.data(), static_cast<std::streamsize>(glb.size()));
    return path;
}

// A BIN chunk whose length fits the GLB only if its own 8-byte header is not counted:
// tinygltf 2.7.0 accepts it and copies past the end of the data (found by fuzz_gltf_load;
// under ASan this test is a heap-buffer-overflow without load_gltf's own check).
TEST(GltfLoadErrors, GlbBinChunkPastTheEnd) {
    const std::string path = write_glb("short_bin.glb", R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":16}]})",
                                       std::string(8, '\0'), 16);
    expect_input_error(path, {"short_bin.glb", "invalid GLB", "BIN chunk of 16 bytes", "past the end of the data"});
}

// An image in a bufferView that runs past its buffer: tinygltf 2.7.0 hands the view to the
// decoder unchecked (found by fuzz_gltf_load: stb_image read past the BIN chunk).
TEST(GltfLoadErrors, GlbImageViewPastItsBuffer) {
    const std::string path = write_glb("image_view.glb", R"({"asset":{"version":"2.0"},
        "buffers":[{"byteLength":16}],
        "bufferViews":[{"buffer":0,"byteOffset":8,"byteLength":24}],
        "images":[{"bufferView":0,"mimeType":"image/png"}]})",
                                       std::string(16, '\0'), 16);
    expect_input_error(path, {"image_view.glb", "image 0: bufferView 0 (bytes 8 + 24) extends "
                                                "past the end of buffer 0 (16 bytes)"});
}

// A buffer URI that names a directory: tinygltf's own file reader sized it at 9.2e18 bytes
// (std::bad_alloc; found by fuzz_gltf_load).
TEST(GltfLoadErrors, BufferUriIsADirectory) {
    const std::string path = (test::temp_dir() / "dir_uri.gltf").string();
    std::ofstream(path) << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"/"}]})";
    expect_input_error(path, {"dir_uri.gltf", "invalid glTF", "not a regular file"});
}

TEST(GltfLoadErrors, NoMeshes) {
    expect_input_error(data_path("scene_no_meshes.gltf"), {"scene_no_meshes.gltf", "no meshes"});
}

TEST(GltfLoadErrors, AccessorOutOfRange) {
    expect_input_error(data_path("scene_bad_accessor.gltf"),
                       {"scene_bad_accessor.gltf: mesh 0 primitive 0 POSITION: accessor 7 out of range"});
}

// Policy: a missing texture is an error by default (a MASK leaf without its alpha would
// cast as an opaque card); allow_missing_textures turns it into a warning.
TEST(GltfLoadErrors, MissingTextureIsAnErrorByDefault) {
    expect_input_error(data_path("scene_missing_texture.gltf"),
                       {"scene_missing_texture.gltf", "material 0", "scene_does_not_exist.png", "not found"});
}

TEST(GltfLoadErrors, MissingTextureCanBeAWarning) {
    std::vector<std::string> warnings;
    const Scene s = load_gltf(data_path("scene_missing_texture.gltf"), &warnings, {.allow_missing_textures = true});
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].base_color_texture, -1);
    EXPECT_EQ(s.materials[0].alpha_mode, AlphaMode::Mask);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("scene_does_not_exist.png"), std::string::npos) << warnings[0];
}

TEST(GltfLoadErrors, UndecodableTexture) {
    const auto dir = test::temp_dir();
    std::filesystem::copy_file(data_path("scene_missing_texture.gltf"), dir / "bad_texture.gltf");
    std::ofstream(dir / "scene_does_not_exist.png") << "this is not a PNG";
    expect_input_error((dir / "bad_texture.gltf").string(), {"bad_texture.gltf", "material 0", "cannot be decoded"});
}

} // namespace
} // namespace kmr::scene
