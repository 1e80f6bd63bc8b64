// procedural_forest and procedural_glade: preset trees on a grid ground mesh.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "lawn.hpp"
#include "mesh_build.hpp"
#include "terrain.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <string>
#include <vector>

namespace kmr::scene {
namespace {

using namespace detail;

const char* const kPresets[] = {"maple", "birch", "pine"};

/// Gives up on a tree after this many rejected darts: the square is then as good as full.
constexpr int kDartsPerTree = 2000;

/// The terrain's grid as lawn, the scene's first mesh.
Scene forest_floor(const Terrain& terrain) {
    Scene scene = terrain.mesh();
    cover_with_lawn(scene, 0);
    return scene;
}

/// Adds the tree `params` describe with its base on the terrain at (x, z).
void plant(Scene& scene, const Terrain& terrain, const TreeParams& params, glm::vec2 xz, uint32_t seed) {
    scene.append(procedural_tree(params, seed, {xz.x, terrain.height_at(xz.x, xz.y), xz.y}));
}

/// Trunk positions by dart throwing (a Poisson-disk-like pattern) over |x|, |z| <= reach;
/// `side` only names the square in the error.
std::vector<glm::vec2> scatter(int count, float reach, float min_spacing, float side, Rng& rng) {
    std::vector<glm::vec2> spots;
    spots.reserve(size_t(count));
    const float min_d2 = min_spacing * min_spacing;
    for (int k = 0; k < count; ++k) {
        bool placed = false;
        for (int dart = 0; dart < kDartsPerTree && !placed; ++dart) {
            const glm::vec2 p(rng.uniform(-reach, reach), rng.uniform(-reach, reach));
            placed = std::none_of(spots.begin(), spots.end(), [&](glm::vec2 q) {
                const glm::vec2 d = p - q;
                return glm::dot(d, d) < min_d2;
            });
            if (placed) spots.push_back(p);
        }
        if (!placed)
            throw InputError("procedural_forest: " + std::to_string(count) + " trees " + std::to_string(min_spacing) +
                             " m apart do not fit on a " + std::to_string(side) + " m square (placed " +
                             std::to_string(k) + "); lower trees or min_spacing");
    }
    return spots;
}

} // namespace

Scene procedural_forest(const ForestParams& params, uint32_t seed) {
    if (!(params.trees >= 0 && params.trees <= 1000))
        throw InputError("procedural_forest: trees = " + std::to_string(params.trees) + " is outside [0, 1000]");
    if (!(std::isfinite(params.min_spacing) && params.min_spacing >= 0.0f))
        throw InputError("procedural_forest: min_spacing must be a finite number of metres >= 0");
    if (!(std::isfinite(params.leaves_scale) && params.leaves_scale >= 0.0f && params.leaves_scale <= 4.0f))
        throw InputError("procedural_forest: leaves_scale must be in [0, 4]");
    float crown_radius = 0.0f;
    for (const char* preset : kPresets)
        crown_radius = std::max(crown_radius, tree_preset(preset).crown_radius);
    const float reach = 0.5f * params.side - crown_radius;
    if (!(reach > 0.0f))
        throw InputError("procedural_forest: side = " + std::to_string(params.side) + " m leaves no room for a " +
                         std::to_string(crown_radius) + " m crown inside its edges");

    Rng rng(seed);
    const Terrain terrain(params.side, params.cell_size, params.hill_height, rng.next());
    Scene scene = forest_floor(terrain);
    // Positions first, so the pattern does not depend on which presets are drawn.
    const std::vector<glm::vec2> spots = scatter(params.trees, reach, params.min_spacing, params.side, rng);
    for (size_t k = 0; k < spots.size(); ++k) {
        const std::string preset = kPresets[rng.below(3)];
        TreeParams p = tree_preset(preset);
        p.name = preset + "_" + std::to_string(k);
        p.leaves = int(std::lround(double(p.leaves) * params.leaves_scale));
        plant(scene, terrain, p, spots[k], rng.next());
    }
    return scene;
}

Scene procedural_glade(uint32_t seed) {
    Rng rng(seed);
    const Terrain terrain(40.0f, 1.0f, 0.0f, 0u);
    Scene scene = forest_floor(terrain);
    const float distance = rng.uniform(6.0f, 8.0f), angle = rng.uniform(0.0f, glm::two_pi<float>());
    const glm::vec2 half_offset = 0.5f * distance * glm::vec2(std::cos(angle), std::sin(angle));
    plant(scene, terrain, tree_preset("maple"), -half_offset, rng.next());
    plant(scene, terrain, tree_preset("birch"), half_offset, rng.next());
    return scene;
}

} // namespace kmr::scene
