#pragma once
// What a frame's plan reads of the casters: where each mesh is, whether it casts and
// whether the wind moves it. No GPU objects, so a plan is made and tested without a device.

#include "komorebi/scene/scene.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace kmr {

/// How far wind may move a vertex from its rest position, metres (culling margin).
constexpr double kWindReach = 0.5;

struct SceneSummary {
    struct Mesh {
        scene::Bounds bounds; ///< world bounds at rest
        bool casts = true;
        bool moves = false; ///< has wind data: may leave `bounds` by up to kWindReach
    };
    glm::dvec3 origin{0.0};   ///< the local origin positions are uploaded relative to
    scene::Bounds casters;    ///< world bounds of every caster
    std::vector<Mesh> meshes; ///< in draw order (GpuScene::draws)
};

} // namespace kmr
