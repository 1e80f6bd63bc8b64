// procedural_forest and procedural_glade: preset trees on a grid ground mesh.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "lawn.hpp"
#include "mesh_build.hpp"
#include "terrain.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace kmr::scene {
namespace {

using namespace detail;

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

/// The trunks placed so far, bucketed on a grid of min_spacing cells so that a dart
/// looks at the 3 x 3 cells around it only (100 000 trees in seconds, not hours).
class SpotGrid {
  public:
    SpotGrid(float reach, float min_spacing)
        : reach_(reach), min_d2_(min_spacing * min_spacing), cell_(std::max(min_spacing, 2.0f * reach / 4096.0f)),
          cells_(int(std::ceil(2.0f * reach / cell_)) + 1), buckets_(size_t(cells_) * size_t(cells_)) {}

    bool free(glm::vec2 p) const {
        const glm::ivec2 c = cell(p);
        for (int j = std::max(c.y - 1, 0); j <= std::min(c.y + 1, cells_ - 1); ++j)
            for (int i = std::max(c.x - 1, 0); i <= std::min(c.x + 1, cells_ - 1); ++i)
                for (glm::vec2 q : buckets_[size_t(j) * size_t(cells_) + size_t(i)]) {
                    const glm::vec2 d = p - q;
                    if (glm::dot(d, d) < min_d2_) return false;
                }
        return true;
    }
    void add(glm::vec2 p) {
        const glm::ivec2 c = cell(p);
        buckets_[size_t(c.y) * size_t(cells_) + size_t(c.x)].push_back(p);
    }

  private:
    glm::ivec2 cell(glm::vec2 p) const {
        return glm::clamp(glm::ivec2(glm::floor((p + reach_) / cell_)), glm::ivec2(0), glm::ivec2(cells_ - 1));
    }
    float reach_, min_d2_, cell_;
    int cells_;
    std::vector<std::vector<glm::vec2>> buckets_;
};

/// Trunk positions by dart throwing (a Poisson-disk-like pattern) over |x|, |z| <= reach;
/// `side` only names the square in the error.
std::vector<glm::vec2> scatter(int count, float reach, float min_spacing, float side, Rng& rng) {
    std::vector<glm::vec2> spots;
    spots.reserve(size_t(count));
    SpotGrid grid(reach, min_spacing);
    for (int k = 0; k < count; ++k) {
        bool placed = false;
        for (int dart = 0; dart < kDartsPerTree && !placed; ++dart) {
            const glm::vec2 p(rng.uniform(-reach, reach), rng.uniform(-reach, reach));
            placed = grid.free(p);
            if (placed) spots.push_back(p), grid.add(p);
        }
        if (!placed)
            throw InputError("procedural_forest: " + std::to_string(count) + " trees " + std::to_string(min_spacing) +
                             " m apart do not fit on a " + std::to_string(side) + " m square (placed " +
                             std::to_string(k) + "); lower trees or min_spacing");
    }
    return spots;
}

/// Every tree an instance of one of `species` trees built once at the origin: the first
/// `species` trees take each species in turn, the rest one at random; each turned about
/// its trunk and scaled by 0.85-1.15.
void plant_instanced(Scene& scene, const Terrain& terrain, const ForestParams& params,
                     const std::vector<glm::vec2>& spots, Rng& rng) {
    const size_t species = std::min(size_t(params.species), spots.size());
    std::vector<std::vector<size_t>> meshes_of(species); // each species' meshes in `scene`
    for (size_t s = 0; s < species; ++s) {
        const std::string& preset = params.presets[s % params.presets.size()];
        TreeParams p = tree_preset(preset);
        p.name = preset + "_species" + std::to_string(s);
        p.leaves = int(std::lround(double(p.leaves) * params.leaves_scale));
        p.sprigs = int(std::lround(double(p.sprigs) * params.leaves_scale));
        const size_t first = scene.meshes.size();
        scene.append(procedural_tree(p, rng.next()));
        for (size_t m = first; m < scene.meshes.size(); ++m)
            meshes_of[s].push_back(m);
    }
    for (size_t k = 0; k < spots.size(); ++k) {
        const size_t s = k < species ? k : rng.below(uint32_t(species));
        const float yaw = rng.uniform(0.0f, glm::two_pi<float>()), scale = rng.uniform(0.85f, 1.15f);
        const glm::vec3 base(spots[k].x, terrain.height_at(spots[k].x, spots[k].y), spots[k].y);
        const glm::mat4 at =
            glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), base), yaw, glm::vec3(0, 1, 0)), glm::vec3(scale));
        for (size_t m : meshes_of[s])
            scene.meshes[m].instances.push_back(Instance::from_matrix(at));
    }
}

} // namespace

Scene procedural_forest(const ForestParams& params, uint32_t seed) {
    const int max_trees = params.species > 0 ? 100000 : 1000;
    if (!(params.trees >= 0 && params.trees <= max_trees))
        throw InputError("procedural_forest: trees = " + std::to_string(params.trees) + " is outside [0, " +
                         std::to_string(max_trees) + "]" + (params.species > 0 ? "" : " (more with species > 0)"));
    if (params.species < 0) throw InputError("procedural_forest: species must be >= 0");
    if (params.presets.empty()) throw InputError("procedural_forest: presets must name at least one tree_preset");
    if (!(std::isfinite(params.min_spacing) && params.min_spacing >= 0.0f))
        throw InputError("procedural_forest: min_spacing must be a finite number of metres >= 0");
    if (!(std::isfinite(params.leaves_scale) && params.leaves_scale >= 0.0f && params.leaves_scale <= 4.0f))
        throw InputError("procedural_forest: leaves_scale must be in [0, 4]");
    float crown_radius = 0.0f;
    for (const std::string& preset : params.presets)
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
    if (params.species > 0) {
        plant_instanced(scene, terrain, params, spots, rng);
        return scene;
    }
    for (size_t k = 0; k < spots.size(); ++k) {
        const std::string& preset = params.presets[rng.below(uint32_t(params.presets.size()))];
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
