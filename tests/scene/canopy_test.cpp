// The canopy seen from overhead at 1 cm texels must be mostly closed with small gaps:
// the pinholes that form sun images. A uniform blur (no gaps) or a sieve of big holes
// would both defeat the module.

#include "komorebi/scene/procedural.hpp"
#include "scene_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace kmr::scene {
namespace {

/// Top-down alpha-tested coverage of a scene on a square grid of `texel` metres.
struct CoverageMap {
    float x0, z0, texel;
    int n;
    std::vector<uint8_t> covered;

    CoverageMap(float cx, float cz, float half, float texel_size)
        : x0(cx - half), z0(cz - half), texel(texel_size), n(static_cast<int>(2 * half / texel_size)),
          covered(size_t(n) * n, 0) {}

    void add(const Scene& s) {
        for (const Mesh& m : s.meshes) {
            const Material& mat = s.materials[m.material];
            const Texture* tex = mat.base_color_texture >= 0 ? &s.textures[mat.base_color_texture] : nullptr;
            for (size_t t = 0; t < m.indices.size(); t += 3)
                add_triangle(m, t, mat, tex);
        }
    }

    void add_triangle(const Mesh& m, size_t t, const Material& mat, const Texture* tex) {
        const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
        const glm::vec3 a = m.positions[i0], b = m.positions[i1], c = m.positions[i2];
        const int ia = std::max(0, static_cast<int>((std::min({a.x, b.x, c.x}) - x0) / texel));
        const int ib = std::min(n - 1, static_cast<int>((std::max({a.x, b.x, c.x}) - x0) / texel));
        const int ja = std::max(0, static_cast<int>((std::min({a.z, b.z, c.z}) - z0) / texel));
        const int jb = std::min(n - 1, static_cast<int>((std::max({a.z, b.z, c.z}) - z0) / texel));
        for (int j = ja; j <= jb; ++j)
            for (int i = ia; i <= ib; ++i) {
                glm::vec3 w;
                const float x = x0 + (static_cast<float>(i) + 0.5f) * texel,
                            z = z0 + (static_cast<float>(j) + 0.5f) * texel;
                if (!test::barycentric_xz(a, b, c, x, z, w) || w.x < 0 || w.y < 0 || w.z < 0) continue;
                if (mat.alpha_mode == AlphaMode::Mask && tex) {
                    const glm::vec2 uv = w.x * m.uvs[i0] + w.y * m.uvs[i1] + w.z * m.uvs[i2];
                    const auto u =
                        std::clamp(static_cast<int>(uv.x * static_cast<float>(tex->width)), 0, int(tex->width) - 1);
                    const auto v =
                        std::clamp(static_cast<int>(uv.y * static_cast<float>(tex->height)), 0, int(tex->height) - 1);
                    const float alpha =
                        tex->rgba[(size_t(v) * tex->width + u) * 4 + 3] / 255.0f * mat.base_color_factor.a;
                    if (alpha < mat.alpha_cutoff) continue;
                }
                covered[size_t(j) * n + i] = 1;
            }
    }
};

/// Open fraction and mean gap area (texels) over 4-connected open components.
void gap_stats(const CoverageMap& map, double& open_fraction, double& mean_gap, double& p90_gap) {
    const int n = map.n;
    std::vector<uint8_t> seen(map.covered);
    std::vector<size_t> sizes;
    size_t open = 0;
    std::vector<int> stack;
    for (int start = 0; start < n * n; ++start) {
        if (seen[start]) continue;
        size_t size = 0;
        stack.push_back(start);
        seen[start] = 1;
        while (!stack.empty()) {
            const int p = stack.back();
            stack.pop_back();
            ++size;
            const int i = p % n, j = p / n;
            for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int ni = i + di, nj = j + dj;
                if (ni < 0 || nj < 0 || ni >= n || nj >= n || seen[nj * n + ni]) continue;
                seen[nj * n + ni] = 1;
                stack.push_back(nj * n + ni);
            }
        }
        sizes.push_back(size);
        open += size;
    }
    open_fraction = static_cast<double>(open) / (double(n) * n);
    mean_gap = sizes.empty() ? 0.0 : static_cast<double>(open) / static_cast<double>(sizes.size());
    std::sort(sizes.begin(), sizes.end());
    p90_gap = sizes.empty() ? 0.0 : static_cast<double>(sizes[sizes.size() * 9 / 10]);
}

class Canopy : public ::testing::TestWithParam<const char*> {};

TEST_P(Canopy, OverheadGapsAreSmallPinholes) {
    const TreeParams p = tree_preset(GetParam());
    const Scene tree = procedural_tree(p, 1u);
    // The central part of the crown, where a sun overhead sees the full canopy depth.
    CoverageMap map(0.0f, 0.0f, 0.5f * p.crown_radius, 0.01f);
    map.add(tree);
    double open = 0, mean_gap = 0, p90 = 0;
    gap_stats(map, open, mean_gap, p90);
    RecordProperty("open_fraction", std::to_string(open));
    RecordProperty("mean_gap_cm2", std::to_string(mean_gap));
    std::printf("%s: open %.3f, mean gap %.1f cm^2, p90 gap %.0f cm^2\n", GetParam(), open, mean_gap, p90);
    EXPECT_GT(open, 0.01) << "some light must get through";
    EXPECT_LT(open, 0.35) << "the canopy must be mostly closed";
    EXPECT_LT(mean_gap, 25.0) << "gaps should be a few cm across (pinholes), not windows";
}

INSTANTIATE_TEST_SUITE_P(Presets, Canopy, ::testing::Values("maple", "birch", "pine"));

} // namespace
} // namespace kmr::scene
