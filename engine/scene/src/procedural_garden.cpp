// Receivers (ground, box, bench) and the default garden scene.

#include "komorebi/scene/procedural.hpp"
#include "mesh_build.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace kmr::scene {

using namespace detail;

Scene ground_plane(float half_size) {
    Scene scene;
    Mesh& m = add_mesh(scene, "ground", add_material(scene, flat_material("ground", {0.22f, 0.20f, 0.15f})));
    const float h = half_size;
    add_quad(m, {-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}, {0, 1, 0});
    // UVs in metres so a detail texture tiles at 1 m.
    for (glm::vec2& uv : m.uvs)
        uv = (uv * 2.0f - 1.0f) * h;
    return scene;
}

namespace {

/// Periodic value noise on a `period`-cell lattice over the unit square, smoothstep-blended.
float value_noise(glm::vec2 p, int period, uint32_t seed) {
    auto hash = [&](int i, int j) {
        uint32_t h = uint32_t((i % period + period) % period) * 73856093u ^
                     uint32_t((j % period + period) % period) * 19349663u ^ seed * 83492791u;
        h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
        return float(h & 0xffffu) / 65535.0f;
    };
    const glm::vec2 q = p * float(period), c = glm::floor(q), f = q - c;
    const glm::vec2 w = f * f * (3.0f - 2.0f * f);
    const int i = int(c.x), j = int(c.y);
    return glm::mix(glm::mix(hash(i, j), hash(i + 1, j), w.x), glm::mix(hash(i, j + 1), hash(i + 1, j + 1), w.x), w.y);
}

/// A tileable lawn (linear albedo, as the UNORM upload reads it): grass, drier grass and bare soil in patches of ~1-3 m
/// (the texture covers kGroundTile metres), with a fine grain that stays above the texel size so that the unmipmapped
/// texture does not sparkle far away.
constexpr float kGroundTile = 16.0f;

Texture lawn_texture(uint32_t size) {
    Texture t;
    t.name = "lawn";
    t.width = t.height = size;
    t.rgba.resize(size_t(size) * size * 4);
    const glm::vec3 grass(0.16f, 0.25f, 0.07f), dry(0.32f, 0.31f, 0.14f), soil(0.27f, 0.20f, 0.13f);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const glm::vec2 p((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
            const float patches =
                0.55f * value_noise(p, 8, 1u) + 0.3f * value_noise(p, 16, 2u) + 0.15f * value_noise(p, 32, 3u);
            const float bare = value_noise(p, 6, 4u);
            const float grain = value_noise(p, 128, 5u) - 0.5f;
            glm::vec3 c = glm::mix(grass, dry, glm::smoothstep(0.45f, 0.7f, patches));
            c = glm::mix(c, soil, glm::smoothstep(0.68f, 0.82f, bare));
            c *= 1.0f + 0.25f * grain;
            for (int k = 0; k < 3; ++k)
                t.rgba[(size_t(y) * size + x) * 4 + k] = uint8_t(std::lround(255.0f * glm::clamp(c[k], 0.0f, 1.0f)));
            t.rgba[(size_t(y) * size + x) * 4 + 3] = 255;
        }
    return t;
}

/// The garden's lawn: ground_plane with the lawn texture over kGroundTile-metre tiles.
Scene lawn(float half_size) {
    Scene scene = ground_plane(half_size);
    scene.textures.push_back(lawn_texture(512));
    Material& m = scene.materials[scene.meshes[0].material];
    m.name = "lawn";
    m.base_color_factor = glm::vec4(1.0f);
    m.base_color_texture = 0;
    for (glm::vec2& uv : scene.meshes[0].uvs)
        uv /= kGroundTile;
    return scene;
}

} // namespace

Scene box(glm::vec3 centre, glm::vec3 half_extents, const std::string& name) {
    Scene scene;
    Mesh& m = add_mesh(scene, name, add_material(scene, flat_material(name, {0.55f, 0.42f, 0.30f})));
    add_box(m, glm::translate(glm::mat4(1.0f), centre), half_extents);
    return scene;
}

Scene bench(glm::vec3 position, float yaw_degrees) {
    Scene scene;
    Mesh& m = add_mesh(scene, "bench", add_material(scene, flat_material("bench", {0.45f, 0.30f, 0.18f})));
    const glm::mat4 xf =
        glm::rotate(glm::translate(glm::mat4(1.0f), position), glm::radians(yaw_degrees), glm::vec3(0, 1, 0));
    auto part = [&](glm::vec3 centre, glm::vec3 half) { add_box(m, glm::translate(xf, centre), half); };
    part({0.0f, 0.43f, 0.0f}, {0.80f, 0.025f, 0.20f});  // seat
    part({0.0f, 0.75f, 0.19f}, {0.80f, 0.12f, 0.015f}); // backrest
    for (float x : {-0.72f, 0.72f})
        for (float z : {-0.16f, 0.16f})
            part({x, 0.2025f, z}, {0.03f, 0.2025f, 0.03f}); // legs
    for (float x : {-0.72f, 0.72f})
        part({x, 0.59f, 0.19f}, {0.03f, 0.14f, 0.015f}); // back posts
    return scene;
}

Scene sample_garden() {
    Scene scene = lawn(40.0f); // 80 m: a 15 degree sun throws the crowns' spots 35 m
    scene.append(procedural_tree(tree_preset("maple"), 1u, {-3.0f, 0.0f, -2.0f}));
    scene.append(procedural_tree(tree_preset("birch"), 2u, {4.0f, 0.0f, 1.5f}));
    scene.append(procedural_tree(tree_preset("pine"), 3u, {-1.0f, 0.0f, 6.0f}));
    scene.append(bench({-2.5f, 0.0f, 0.5f}, 10.0f));
    scene.append(box({5.5f, 0.3f, -0.5f}, {0.3f, 0.3f, 0.3f}, "crate"));
    return scene;
}

} // namespace kmr::scene
