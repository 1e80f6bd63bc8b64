#include "komorebi/scene/scene.hpp"

#include <string>
#include <utility>

namespace kmr::scene {

Instance Instance::from_matrix(const glm::mat4& m) {
    Instance i;
    for (int r = 0; r < 3; ++r)
        i.rows[r] = {m[0][r], m[1][r], m[2][r], m[3][r]}; // glm is column major
    return i;
}

glm::mat4 Instance::matrix() const {
    glm::mat4 m(1.0f);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            m[c][r] = rows[r][c];
    return m;
}

Bounds Instance::apply(const Bounds& local) const {
    Bounds b;
    if (local.empty()) return b;
    for (int corner = 0; corner < 8; ++corner)
        b.extend(apply(glm::vec3(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                                 corner & 4 ? local.max.z : local.min.z)));
    return b;
}

Bounds Mesh::local_bounds() const {
    Bounds b;
    for (const glm::vec3& p : positions)
        b.extend(p);
    return b;
}

Bounds Mesh::world_bounds() const {
    const Bounds local = local_bounds();
    if (instances.empty()) return local;
    Bounds b;
    for (const Instance& i : instances)
        b.extend(i.apply(local));
    return b;
}

Bounds Scene::caster_bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        if (m.casts) b.extend(m.world_bounds());
    return b;
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        b.extend(m.world_bounds());
    return b;
}

size_t Scene::triangle_count() const {
    size_t n = 0;
    for (const Mesh& m : meshes)
        n += m.indices.size() / 3 * m.copies();
    return n;
}

Scene Scene::flattened() const {
    Scene out;
    out.materials = materials;
    out.textures = textures;
    for (const Mesh& m : meshes) {
        if (m.instances.empty()) {
            out.meshes.push_back(m);
            continue;
        }
        for (size_t k = 0; k < m.instances.size(); ++k) {
            const Instance& at = m.instances[k];
            Mesh copy = m;
            copy.instances.clear();
            copy.name = m.name + "#" + std::to_string(k);
            for (glm::vec3& p : copy.positions)
                p = at.apply(p);
            const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(at.matrix())));
            for (glm::vec3& v : copy.normals)
                v = glm::normalize(n * v);
            for (WindVertex& w : copy.wind)
                w.pivot = at.apply(w.pivot);
            // A mirroring placement flips the winding; swap two corners to keep fronts front.
            if (glm::determinant(glm::mat3(at.matrix())) < 0.0f)
                for (size_t t = 0; t + 2 < copy.indices.size(); t += 3)
                    std::swap(copy.indices[t + 1], copy.indices[t + 2]);
            out.meshes.push_back(std::move(copy));
        }
    }
    return out;
}

void Scene::append(Scene other) {
    const auto texture_base = static_cast<int32_t>(textures.size());
    const auto material_base = static_cast<uint32_t>(materials.size());
    for (Texture& t : other.textures)
        textures.push_back(std::move(t));
    for (Material& m : other.materials) {
        if (m.base_color_texture >= 0) m.base_color_texture += texture_base;
        materials.push_back(std::move(m));
    }
    for (Mesh& m : other.meshes) {
        m.material += material_base;
        meshes.push_back(std::move(m));
    }
}

} // namespace kmr::scene
