#include "komorebi/scene/derived_wind.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

namespace kmr::scene {
namespace {

/// Opaque meshes flatter than this are ground, table tops or walls seen edge on: never wood.
constexpr float kMinWoodHeight = 0.5f;
/// Vertices are welded on this grid before cards are told apart (exporters split vertices
/// at UV and normal seams, which would otherwise break one card into its triangles).
constexpr float kWeldGrid = 1e-3f;
/// A foliage piece wider than max(kCardMaxSide, kCardMaxShare * height) is not a card.
constexpr float kCardMaxSide = 1.5f;
constexpr float kCardMaxShare = 0.15f;
/// The wood's lowest band, as a share of its height, whose vertices place the trunk axis.
constexpr float kTrunkFootShare = 0.05f;
/// Foliage in fewer separate pieces than this is a fence, a grille or a decal, not a crown.
constexpr uint32_t kMinCards = 8;
/// A world-space group wider than this many times its height is a stand of trees merged
/// into one mesh: one axis would bend it as a single tree, so it stays still.
constexpr float kMaxWidthPerHeight = 3.0f;

bool alpha_tested(const Scene& scene, const Mesh& mesh) {
    return scene.materials[mesh.material].alpha_mode != AlphaMode::Opaque;
}

bool is_foliage(const Scene& scene, const Mesh& mesh) {
    return mesh.casts && mesh.wind.empty() && alpha_tested(scene, mesh) && !mesh.positions.empty();
}

bool is_wood(const Scene& scene, const Mesh& mesh) {
    if (!mesh.casts || !mesh.wind.empty() || alpha_tested(scene, mesh) || mesh.positions.empty()) return false;
    const Bounds b = mesh.local_bounds();
    return b.max.y - b.min.y >= kMinWoodHeight;
}

/// The bytes of a mesh's instances: meshes placed by the same instances are one asset.
std::string placement_key(const Mesh& mesh) {
    std::string key(mesh.instances.size() * sizeof(Instance), '\0');
    if (!key.empty()) std::memcpy(key.data(), mesh.instances.data(), key.size());
    return key;
}

/// Area where two boxes' footprints (x, z) overlap; 0 when they do not.
float footprint_overlap(const Bounds& a, const Bounds& b) {
    const float x = std::min(a.max.x, b.max.x) - std::max(a.min.x, b.min.x);
    const float z = std::min(a.max.z, b.max.z) - std::max(a.min.z, b.min.z);
    return x < 0.0f || z < 0.0f ? 0.0f : std::max(x * z, 1e-6f);
}

struct DisjointSets {
    std::vector<uint32_t> parent;
    explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    uint32_t find(uint32_t i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    }
    void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

struct Tree {
    std::vector<size_t> foliage, wood; ///< mesh indices
    bool instanced = false;
};

Bounds bounds_of(const Scene& scene, const std::vector<size_t>& meshes) {
    Bounds b;
    for (size_t m : meshes)
        b.extend(scene.meshes[m].local_bounds());
    return b;
}

/// Foliage meshes grouped into trees, then each wood mesh given to the tree whose crown
/// stands over it.
std::vector<Tree> find_trees(const Scene& scene) {
    std::vector<Tree> trees;
    std::map<std::string, size_t> by_placement;
    std::vector<size_t> world_foliage;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (!is_foliage(scene, mesh)) continue;
        if (mesh.instances.empty()) {
            world_foliage.push_back(m);
            continue;
        }
        auto [it, added] = by_placement.try_emplace(placement_key(mesh), trees.size());
        if (added) trees.emplace_back().instanced = true;
        trees[it->second].foliage.push_back(m);
    }
    // World-space foliage: meshes whose footprints overlap are one crown.
    DisjointSets crowns(world_foliage.size());
    for (size_t i = 0; i < world_foliage.size(); ++i)
        for (size_t j = i + 1; j < world_foliage.size(); ++j)
            if (footprint_overlap(scene.meshes[world_foliage[i]].local_bounds(),
                                  scene.meshes[world_foliage[j]].local_bounds()) > 0.0f)
                crowns.join(uint32_t(i), uint32_t(j));
    std::map<uint32_t, size_t> by_crown;
    for (size_t i = 0; i < world_foliage.size(); ++i) {
        auto [it, added] = by_crown.try_emplace(crowns.find(uint32_t(i)), trees.size());
        if (added) trees.emplace_back();
        trees[it->second].foliage.push_back(world_foliage[i]);
    }

    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (!is_wood(scene, mesh)) continue;
        const Bounds wood = mesh.local_bounds();
        const std::string key = placement_key(mesh);
        size_t best = trees.size();
        float best_overlap = 0.0f;
        for (size_t t = 0; t < trees.size(); ++t) {
            const Mesh& first = scene.meshes[trees[t].foliage.front()];
            if (trees[t].instanced != !mesh.instances.empty()) continue;
            if (trees[t].instanced && placement_key(first) != key) continue;
            const Bounds crown = bounds_of(scene, trees[t].foliage);
            const float overlap = footprint_overlap(wood, crown);
            if (wood.max.y >= crown.min.y && overlap > best_overlap) best = t, best_overlap = overlap;
        }
        if (best < trees.size()) trees[best].wood.push_back(m);
    }
    return trees;
}

/// A tree's trunk axis and size, in the space its meshes are stored in.
struct TreeFrame {
    glm::vec3 base{0.0f}; ///< the trunk's foot
    float height = 1.0f;  ///< from the foot to the highest vertex
    float radius = 1.0f;  ///< the farthest vertex from the axis, horizontally

    float distance_from_axis(glm::vec3 p) const { return glm::length(glm::vec2(p.x - base.x, p.z - base.z)); }
    float branch_weight(glm::vec3 p) const {
        const float h = std::clamp((p.y - base.y) / height, 0.0f, 1.0f);
        const float r = std::min(distance_from_axis(p) / radius, 1.0f);
        return std::clamp(0.1f * h * h + 0.9f * r * std::sqrt(h), 0.0f, 1.0f);
    }
};

TreeFrame tree_frame(const Scene& scene, const Tree& tree) {
    const Bounds wood = bounds_of(scene, tree.wood);
    Bounds all = bounds_of(scene, tree.foliage);
    all.extend(wood);
    TreeFrame f;
    if (!wood.empty()) {
        const float foot = wood.min.y + kTrunkFootShare * (wood.max.y - wood.min.y);
        glm::dvec2 sum(0.0);
        size_t count = 0;
        for (size_t m : tree.wood)
            for (const glm::vec3& p : scene.meshes[m].positions)
                if (p.y <= foot) sum += glm::dvec2(p.x, p.z), ++count;
        const glm::vec2 axis = glm::vec2(sum / double(std::max<size_t>(count, 1)));
        f.base = {axis.x, wood.min.y, axis.y};
    } else {
        f.base = {0.5f * (all.min.x + all.max.x), std::min(0.0f, all.min.y), 0.5f * (all.min.z + all.max.z)};
    }
    f.height = std::max(all.max.y - f.base.y, 0.1f);
    f.radius = 0.1f;
    for (size_t m : tree.foliage)
        for (const glm::vec3& p : scene.meshes[m].positions)
            f.radius = std::max(f.radius, f.distance_from_axis(p));
    for (size_t m : tree.wood)
        for (const glm::vec3& p : scene.meshes[m].positions)
            f.radius = std::max(f.radius, f.distance_from_axis(p));
    return f;
}

/// Each vertex's connected piece (vertices welded on kWeldGrid first), numbered from 0.
struct Pieces {
    std::vector<uint32_t> of_vertex;
    uint32_t count = 0;
};

Pieces connected_pieces(const Mesh& mesh) {
    struct GridHash {
        size_t operator()(const glm::i64vec3& k) const {
            // Unsigned: the products wrap, as a hash may.
            const uint64_t x = uint64_t(k.x), y = uint64_t(k.y), z = uint64_t(k.z);
            return size_t(x * 73856093u ^ y * 19349663u ^ z * 83492791u);
        }
    };
    std::unordered_map<glm::i64vec3, uint32_t, GridHash> cells;
    std::vector<uint32_t> welded(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        // Clamped so that far-off (or absurd) positions still round to a representable cell.
        const glm::dvec3 q = glm::clamp(glm::dvec3(mesh.positions[i]) / double(kWeldGrid), -4e18, 4e18);
        const glm::i64vec3 key(std::llround(q.x), std::llround(q.y), std::llround(q.z));
        welded[i] = cells.try_emplace(key, uint32_t(cells.size())).first->second;
    }
    DisjointSets sets(cells.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        sets.join(welded[mesh.indices[t]], welded[mesh.indices[t + 1]]);
        sets.join(welded[mesh.indices[t]], welded[mesh.indices[t + 2]]);
    }
    std::unordered_map<uint32_t, uint32_t> number;
    Pieces pieces;
    pieces.of_vertex.resize(mesh.positions.size());
    for (size_t i = 0; i < pieces.of_vertex.size(); ++i)
        pieces.of_vertex[i] = number.try_emplace(sets.find(welded[i]), uint32_t(number.size())).first->second;
    pieces.count = uint32_t(number.size());
    return pieces;
}

/// A phase in [0, 1) for card `k` (an integer hash, so neighbouring cards are unrelated).
float card_phase(uint32_t k) {
    k ^= k >> 16, k *= 0x7feb352dU, k ^= k >> 15, k *= 0x846ca68bU, k ^= k >> 16;
    return float(k >> 8) / float(1u << 24);
}

/// Wind for one foliage mesh: rigid cards with flutter, per-vertex weights for big pieces.
/// Returns the number of cards.
size_t derive_foliage(Mesh& mesh, const Pieces& pieces, const TreeFrame& f, uint32_t& next_card) {
    std::vector<std::vector<uint32_t>> vertices(pieces.count);
    for (uint32_t i = 0; i < pieces.of_vertex.size(); ++i)
        vertices[pieces.of_vertex[i]].push_back(i);
    mesh.wind.assign(mesh.positions.size(), WindVertex{});
    const float card_max = std::max(kCardMaxSide, kCardMaxShare * f.height);
    size_t cards = 0;
    for (const std::vector<uint32_t>& vs : vertices) {
        Bounds b;
        for (uint32_t i : vs)
            b.extend(mesh.positions[i]);
        const glm::vec3 extent = b.max - b.min;
        if (std::max({extent.x, extent.y, extent.z}) > card_max) {
            for (uint32_t i : vs)
                mesh.wind[i] = {f.base, f.branch_weight(mesh.positions[i]), 0.0f, 0.0f};
            continue;
        }
        const uint32_t attach = *std::min_element(vs.begin(), vs.end(), [&](uint32_t i, uint32_t j) {
            return f.distance_from_axis(mesh.positions[i]) < f.distance_from_axis(mesh.positions[j]);
        });
        const glm::vec3 a = mesh.positions[attach];
        float far = 0.0f;
        for (uint32_t i : vs)
            far = std::max(far, glm::length(mesh.positions[i] - a));
        // Bends around a point halfway out from the axis at the card's height, so the
        // bend's phase (taken from the pivot in wind.glsl) varies over the crown.
        const glm::vec3 pivot(0.5f * (f.base.x + a.x), a.y, 0.5f * (f.base.z + a.z));
        const float weight = f.branch_weight(a), phase = card_phase(next_card++);
        for (uint32_t i : vs) {
            const float flutter = far > 0.0f ? glm::length(mesh.positions[i] - a) / far : 0.0f;
            mesh.wind[i] = {pivot, weight, flutter, phase};
        }
        ++cards;
    }
    return cards;
}

template <class... Numbers> std::string format(const char* fmt, Numbers... numbers) {
    char text[160];
    std::snprintf(text, sizeof text, fmt, numbers...);
    return text;
}

} // namespace

size_t derive_wind(Scene& scene, std::vector<std::string>* notes) {
    const std::vector<Tree> trees = find_trees(scene);
    size_t derived = 0;
    uint32_t next_card = 0;
    for (const Tree& tree : trees) {
        std::vector<Pieces> pieces;
        uint32_t piece_count = 0;
        for (size_t m : tree.foliage)
            piece_count += pieces.emplace_back(connected_pieces(scene.meshes[m])).count;
        if (piece_count < kMinCards) continue;
        std::string names;
        for (size_t m : tree.foliage)
            names += (names.empty() ? "'" : ", '") + scene.meshes[m].name + "'";
        for (size_t m : tree.wood)
            names += ", '" + scene.meshes[m].name + "'";
        const TreeFrame f = tree_frame(scene, tree);
        if (!tree.instanced) {
            Bounds all = bounds_of(scene, tree.foliage);
            all.extend(bounds_of(scene, tree.wood));
            const float width = std::max(all.max.x - all.min.x, all.max.z - all.min.z);
            if (width > kMaxWidthPerHeight * f.height) {
                if (notes)
                    notes->push_back("meshes " + names +
                                     format(": no wind attributes and %.1f m wide for %.1f m of height (many trees in "
                                            "one mesh?): left still",
                                            double(width), double(f.height)));
                continue;
            }
        }
        size_t cards = 0;
        for (size_t k = 0; k < tree.foliage.size(); ++k)
            cards += derive_foliage(scene.meshes[tree.foliage[k]], pieces[k], f, next_card);
        for (size_t m : tree.wood) {
            Mesh& mesh = scene.meshes[m];
            mesh.wind.resize(mesh.positions.size());
            for (size_t i = 0; i < mesh.positions.size(); ++i)
                mesh.wind[i] = {f.base, f.branch_weight(mesh.positions[i]), 0.0f, 0.0f};
        }
        ++derived;
        if (notes)
            notes->push_back("meshes " + names + ": no wind attributes, wind derived for a tree " +
                             format("%.1f m tall and %.1f m across, trunk foot at (%.2f, %.2f, %.2f)", double(f.height),
                                    2.0 * f.radius, double(f.base.x), double(f.base.y), double(f.base.z)) +
                             ", " + std::to_string(cards) + " cards flutter");
    }
    return derived;
}

} // namespace kmr::scene
