#include "komorebi/scene/scene.hpp"

namespace kmr::scene {

Bounds Scene::caster_bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        if (m.casts)
            for (const glm::vec3& p : m.positions)
                b.extend(p);
    return b;
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        for (const glm::vec3& p : m.positions)
            b.extend(p);
    return b;
}

size_t Scene::triangle_count() const {
    size_t n = 0;
    for (const Mesh& m : meshes)
        n += m.indices.size() / 3;
    return n;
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
