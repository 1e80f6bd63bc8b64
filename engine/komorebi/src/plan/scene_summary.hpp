#pragma once
// What a frame's plan reads of the casters: where each mesh and each of its instances is,
// whether it casts and whether the wind moves it, and the runs of instances a pass draws.
// No GPU objects, so a plan is made and tested without a device.

#include "komorebi/scene/scene.hpp"
#include "plan/detail_levels.hpp"

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace kmr {

/// How far wind may move a vertex from its rest position, metres (culling margin).
constexpr double kWindReach = 0.5;

/// Consecutive instances of one draw that a pass draws with one call: instances
/// [first_instance, first_instance + instance_count) of the scene's instance buffer.
struct DrawRun {
    uint32_t draw = 0; ///< index into the meshes (GpuScene::draws)
    uint32_t first_instance = 0;
    uint32_t instance_count = 1;
    uint32_t lod = 0; ///< the level of detail drawn (plan/detail_levels.hpp; 0 = full detail)
    bool operator==(const DrawRun&) const = default;
};

/// What a pass draws: its runs, and how many instances and triangles they hold.
struct DrawList {
    std::vector<DrawRun> runs;
    uint64_t instances = 0;
    uint64_t triangles = 0;
    bool empty() const { return runs.empty(); }
};

struct SceneSummary {
    struct Mesh {
        scene::Bounds bounds; ///< world bounds of every copy at rest
        bool casts = true;
        bool moves = false; ///< has wind data: may leave `bounds` by up to kWindReach
        uint32_t first_instance = 0;
        float card_side = 0.0f; ///< a crown of cards: their mean side, metres (0: no thinned levels)
        std::array<uint32_t, kCardLods> lod_triangles{}; ///< of one copy at each level of detail
        /// A simplified surface: each level's error, metres (levels past the last one empty).
        std::array<float, kCardLods> surface_error{};
        uint32_t lods = 1; ///< levels of detail it has
        /// World bounds at rest of each instance, in instance-buffer order from
        /// first_instance; empty for a mesh placed once (`bounds` is its one copy).
        std::vector<scene::Bounds> instances;
        uint32_t copies() const { return instances.empty() ? 1u : uint32_t(instances.size()); }
    };
    glm::dvec3 origin{0.0};   ///< the local origin positions are uploaded relative to
    scene::Bounds casters;    ///< world bounds of every caster
    std::vector<Mesh> meshes; ///< in draw order (GpuScene::draws)
};

} // namespace kmr
