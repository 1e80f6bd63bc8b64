#include "casters/surface_lods.hpp"

#include <algorithm>
#include <meshoptimizer.h>

namespace kmr {

std::vector<SurfaceLod> simplified_levels(const scene::Mesh& mesh, const scene::Material& material) {
    constexpr size_t kMinTriangles = 256; // below that a copy costs little anyway
    if (mesh.instances.empty() || material.alpha_mode != scene::AlphaMode::Opaque ||
        mesh.indices.size() < 3 * kMinTriangles)
        return {};
    const float* positions = &mesh.positions[0].x;
    const float scale = meshopt_simplifyScale(positions, mesh.positions.size(), sizeof(glm::vec3));
    std::vector<SurfaceLod> levels;
    for (uint32_t level = 1; level < kCardLods; ++level) {
        SurfaceLod lod;
        lod.indices.resize(mesh.indices.size());
        const size_t target = std::max<size_t>(mesh.indices.size() >> (2 * level), 3) / 3 * 3;
        float relative = 0.0f;
        lod.indices.resize(meshopt_simplifySloppy(lod.indices.data(), mesh.indices.data(), mesh.indices.size(),
                                                  positions, mesh.positions.size(), sizeof(glm::vec3), target, 1.0f,
                                                  &relative));
        if (lod.indices.empty()) break; // nothing left to draw: the coarser levels would be empty too
        lod.error = std::max(relative * scale, levels.empty() ? 0.0f : levels.back().error);
        levels.push_back(std::move(lod));
    }
    return levels;
}

} // namespace kmr
