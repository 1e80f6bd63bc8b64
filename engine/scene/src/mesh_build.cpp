#include "mesh_build.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace kmr::scene::detail {

uint32_t add_material(Scene& scene, Material material) {
    scene.materials.push_back(std::move(material));
    return static_cast<uint32_t>(scene.materials.size() - 1);
}

Mesh& add_mesh(Scene& scene, const std::string& name, uint32_t material) {
    Mesh& m = scene.meshes.emplace_back();
    m.name = name;
    m.material = material;
    return m;
}

Material flat_material(const std::string& name, glm::vec3 color) {
    Material m;
    m.name = name;
    m.base_color_factor = glm::vec4(color, 1.0f);
    return m;
}

void add_quad(Mesh& mesh, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, glm::vec3 normal) {
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {p0, p1, p2, p3});
    mesh.normals.insert(mesh.normals.end(), 4, normal);
    mesh.uvs.insert(mesh.uvs.end(), {{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void add_box(Mesh& mesh, const glm::mat4& xf, glm::vec3 half) {
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(xf)));
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            glm::vec3 n(0.0f);
            n[axis] = static_cast<float>(sign);
            // u, v span the face so that u x v = n (counter-clockwise from outside).
            glm::vec3 u(0.0f), v(0.0f);
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = 1.0f;
            if (sign < 0) std::swap(u, v);
            const glm::vec3 c = n * half, du = u * half, dv = v * half;
            auto w = [&](glm::vec3 p) { return glm::vec3(xf * glm::vec4(p, 1.0f)); };
            add_quad(mesh, w(c - du - dv), w(c + du - dv), w(c + du + dv), w(c - du + dv), glm::normalize(nm * n));
        }
}

uint32_t add_frustum(Mesh& mesh, glm::vec3 a, glm::vec3 b, float ra, float rb, int sides) {
    const glm::vec3 axis = glm::normalize(b - a);
    const glm::vec3 e1 = perpendicular(axis);
    const glm::vec3 e2 = glm::cross(axis, e1);
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    const float slope = (ra - rb) / glm::length(b - a); // tilts normals of a cone
    for (int i = 0; i <= sides; ++i) {
        const float phi = glm::two_pi<float>() * static_cast<float>(i % sides) / static_cast<float>(sides);
        const glm::vec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
        const glm::vec3 n = glm::normalize(radial + slope * axis);
        const float u = static_cast<float>(i) / static_cast<float>(sides);
        mesh.positions.insert(mesh.positions.end(), {a + ra * radial, b + rb * radial});
        mesh.normals.insert(mesh.normals.end(), {n, n});
        mesh.uvs.insert(mesh.uvs.end(), {{u, 1.0f}, {u, 0.0f}});
    }
    for (uint32_t i = 0; i < static_cast<uint32_t>(sides); ++i) {
        const uint32_t v = base + 2 * i; // v: bottom i, v+1: top i, v+2: bottom i+1
        mesh.indices.insert(mesh.indices.end(), {v, v + 2, v + 3, v, v + 3, v + 1});
    }
    return base;
}

glm::vec3 perpendicular(glm::vec3 v) {
    const glm::vec3 other = std::abs(v.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(v, other));
}

} // namespace kmr::scene::detail
