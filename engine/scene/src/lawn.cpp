#include "lawn.hpp"

#include <cmath>

namespace kmr::scene::detail {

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

/// Patches of ~1-3 m (the texture covers kGroundTile metres), with a fine grain that stays
/// above the texel size so that the unmipmapped texture does not sparkle far away. Linear
/// albedo, as the UNORM upload reads it.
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

void cover_with_lawn(Scene& scene, size_t mesh_index) {
    scene.textures.push_back(lawn_texture(512));
    Mesh& mesh = scene.meshes[mesh_index];
    Material& m = scene.materials[mesh.material];
    m.name = "lawn";
    m.base_color_factor = glm::vec4(1.0f);
    m.base_color_texture = static_cast<int32_t>(scene.textures.size() - 1);
    for (glm::vec2& uv : mesh.uvs)
        uv /= kGroundTile;
}

} // namespace kmr::scene::detail
