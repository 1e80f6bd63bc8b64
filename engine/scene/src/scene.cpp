#include "komorebi/scene/scene.hpp"

namespace kmr::scene {

Bounds Scene::caster_bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        if (m.casts)
            for (const glm::vec3& p : m.positions) b.extend(p);
    return b;
}

} // namespace kmr::scene
