// Pinhole plates and random mask plates: flat analytic occluders for physics tests.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "mesh_build.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <numeric>

namespace kmr::scene {
namespace {

using namespace detail;

constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};

/// Axis-aligned rectangle [x0, x1] x [z0, z1] at height y as an up-facing quad.
/// Counter-clockwise seen from +Y: (x0,z1) (x1,z1) (x1,z0) (x0,z0), since -Z is north.
void add_rect(Mesh& mesh, float y, float x0, float z0, float x1, float z1) {
    if (x1 <= x0 || z1 <= z0) return;
    add_quad(mesh, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, {x0, y, z0}, kUp);
}

/// Material shared by all plates: plain opaque grey.
uint32_t plate_material(Scene& scene) {
    return add_material(scene, flat_material("plate", glm::vec3(0.5f)));
}

/// Adds the plate with one hole as mesh `name` to `scene`.
void add_pinhole_plate(Scene& scene, const std::string& name, float y, float half, const Hole& hole) {
    if (!(half > 0.0f) || !(hole.size > 0.0f))
        throw InputError(name + ": plate half size and hole size must be positive");
    // The hole's square keep-out region: the square hole itself, or a square 1.5x the
    // circle's radius so that the ring triangles between circle and square are not slivers.
    const float r = hole.shape == HoleShape::Square ? hole.size / 2 : 0.75f * hole.size;
    const float x0 = hole.cx - r, x1 = hole.cx + r, z0 = hole.cz - r, z1 = hole.cz + r;
    if (x0 < -half || x1 > half || z0 < -half || z1 > half)
        throw InputError(name + ": hole at (" + std::to_string(hole.cx) + ", " + std::to_string(hole.cz) +
                         ") does not fit inside the plate");
    Mesh& mesh = add_mesh(scene, name, plate_material(scene));
    // Frame around the keep-out square: full-width south and north strips, then west and
    // east pieces between them.
    add_rect(mesh, y, -half, z1, half, half);
    add_rect(mesh, y, -half, -half, half, z0);
    add_rect(mesh, y, -half, z0, x0, z1);
    add_rect(mesh, y, x1, z0, half, z1);
    if (hole.shape == HoleShape::Square) return;
    // Ring: circle vertex i joined to its radial projection on the square. 64 is a
    // multiple of 8, so the square's corners (45 degree rays) are vertices too.
    constexpr int kSegments = 64;
    const float radius = hole.size / 2;
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (int i = 0; i < kSegments; ++i) {
        const float phi = glm::two_pi<float>() * static_cast<float>(i) / kSegments;
        const glm::vec2 d(std::cos(phi), std::sin(phi));
        const glm::vec2 sq = d * (r / std::max(std::abs(d.x), std::abs(d.y)));
        mesh.positions.push_back({hole.cx + radius * d.x, y, hole.cz + radius * d.y});
        mesh.positions.push_back({hole.cx + sq.x, y, hole.cz + sq.y});
        mesh.normals.insert(mesh.normals.end(), 2, kUp);
        mesh.uvs.insert(mesh.uvs.end(), {{0.5f + 0.5f * d.x * radius / r, 0.5f + 0.5f * d.y * radius / r},
                                         {0.5f + 0.5f * sq.x / r, 0.5f + 0.5f * sq.y / r}});
    }
    for (uint32_t i = 0; i < kSegments; ++i) {
        const uint32_t c0 = base + 2 * i, s0 = c0 + 1;
        const uint32_t c1 = base + 2 * ((i + 1) % kSegments), s1 = c1 + 1;
        // phi grows from +X toward +Z, i.e. clockwise seen from +Y: wind accordingly.
        mesh.indices.insert(mesh.indices.end(), {c0, s1, s0, c0, c1, s1});
    }
}

} // namespace

Scene pinhole_plate(float height, float half_size, const Hole& hole) {
    Scene scene;
    add_pinhole_plate(scene, "pinhole_plate", height, half_size, hole);
    return scene;
}

Scene stacked_plates(float h1, float h2, const Hole& hole1, const Hole& hole2, float half_size) {
    Scene scene;
    add_pinhole_plate(scene, "plate_lower", std::min(h1, h2), half_size, h1 <= h2 ? hole1 : hole2);
    Scene upper;
    add_pinhole_plate(upper, "plate_upper", std::max(h1, h2), half_size, h1 <= h2 ? hole2 : hole1);
    scene.append(std::move(upper));
    return scene;
}

Scene random_mask_plate(float height, float half_size, float open_fraction, float cell_size, uint32_t seed) {
    if (!(cell_size > 0.0f) || !(half_size >= cell_size) || !(open_fraction >= 0.0f && open_fraction <= 1.0f))
        throw InputError("random_mask_plate: need 0 < cell_size <= half_size and open_fraction in [0, 1]");
    const auto n = static_cast<uint32_t>(std::floor(2.0f * half_size / cell_size));
    const size_t cells = size_t(n) * n;
    // Exactly round(f * cells) open cells: a seeded Fisher-Yates shuffle picks which.
    std::vector<uint32_t> order(cells);
    std::iota(order.begin(), order.end(), 0u);
    Rng rng(seed);
    for (size_t i = cells; i > 1; --i)
        std::swap(order[i - 1], order[rng.below(static_cast<uint32_t>(i))]);
    std::vector<bool> open(cells, false);
    const auto n_open = static_cast<size_t>(std::lround(open_fraction * static_cast<float>(cells)));
    for (size_t i = 0; i < n_open; ++i)
        open[order[i]] = true;

    Scene scene;
    Mesh& mesh = add_mesh(scene, "random_mask_plate", plate_material(scene));
    const float origin = -cell_size * static_cast<float>(n) / 2; // centred grid
    for (uint32_t row = 0; row < n; ++row) {                     // row 0 at the north edge (-Z)
        const float z0 = origin + cell_size * static_cast<float>(row), z1 = z0 + cell_size;
        for (uint32_t col = 0; col < n;) {
            if (open[size_t(row) * n + col]) {
                ++col;
                continue;
            }
            uint32_t end = col;
            while (end < n && !open[size_t(row) * n + end])
                ++end; // merge an opaque run
            add_rect(mesh, height, origin + cell_size * static_cast<float>(col), z0,
                     origin + cell_size * static_cast<float>(end), z1);
            col = end;
        }
    }
    return scene;
}

} // namespace kmr::scene
