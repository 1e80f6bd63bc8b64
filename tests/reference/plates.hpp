#pragma once
// Hand-built test geometry for the reference tests: horizontal quads and a plate with a
// square hole, each its own mesh so tests pick the material.

#include "komorebi/scene/scene.hpp"

#include <glm/glm.hpp>

namespace kmr::test {

/// Appends a material and returns its index.
inline uint32_t add_material(scene::Scene& s, scene::AlphaMode mode, float alpha = 1.0f, int32_t texture = -1,
                             float cutoff = 0.5f) {
    scene::Material m;
    m.alpha_mode = mode;
    m.base_color_factor = glm::vec4(1.0f, 1.0f, 1.0f, alpha);
    m.base_color_texture = texture;
    m.alpha_cutoff = cutoff;
    s.materials.push_back(m);
    return static_cast<uint32_t>(s.materials.size() - 1);
}

/// Horizontal rectangle [x0, x1] x [z0, z1] at height y; uv = ((x - x0) / w, (z - z0) / d),
/// so uv (0, 0) is the north-west corner.
inline void add_quad(scene::Scene& s, double x0, double z0, double x1, double z1, double y, uint32_t material) {
    scene::Mesh m;
    m.name = "quad";
    auto v = [y](double x, double z) {
        return glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    };
    m.positions = {v(x0, z0), v(x1, z0), v(x1, z1), v(x0, z1)};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    s.meshes.push_back(m);
}

/// An opaque plate of half-size `half` at height h around (cx, cz), with a square hole of
/// side `hole` centred on (cx, cz), made of four rectangles around it. Keep the plate
/// small: a float triangle's edges are only as precise as its largest coordinate (a 40 m
/// plate shrinks a 2 mm hole by ~1% of its area).
inline scene::Scene pinhole_plate(double h, double hole, double half = 1.0, double cx = 0.0, double cz = 0.0) {
    scene::Scene s;
    const uint32_t mat = add_material(s, scene::AlphaMode::Opaque);
    const double e = hole / 2;
    add_quad(s, cx - half, cz - half, cx - e, cz + half, h, mat); // west
    add_quad(s, cx + e, cz - half, cx + half, cz + half, h, mat); // east
    add_quad(s, cx - e, cz - half, cx + e, cz - e, h, mat);       // north
    add_quad(s, cx - e, cz + e, cx + e, cz + half, h, mat);       // south
    return s;
}

} // namespace kmr::test
