#pragma once
// CPU mirrors of the structs the shaders read (shaders/common/*.glsl), packed as std430, and
// the limits both sides share (komorebi/limits.h).

#include "komorebi/limits.h"

#include <cstdint>
#include <glm/glm.hpp>

namespace kmr {

inline constexpr int kMaxLevels = KOMOREBI_MAX_LEVELS;                 ///< cascade levels of a view
inline constexpr int kMaxSlabs = KOMOREBI_MAX_SLABS;                   ///< layered's height slabs
inline constexpr int kMaxKernelRadius = KOMOREBI_MAX_KERNEL_RADIUS;    ///< texels of the widest sun kernel
inline constexpr uint32_t kFramesInFlight = KOMOREBI_FRAMES_IN_FLIGHT; ///< frames a host may have in flight
/// Cameras a module keeps apart (View::slot): each has its own kept levels and buffers.
inline constexpr uint32_t kMaxViewSlots = 8;
inline constexpr double kWindPeriod = KOMOREBI_WIND_PERIOD; ///< seconds after which the wind repeats

/// shaders/common/light_space.glsl: LightSpaceGpu (64 bytes).
struct LightSpaceGpu {
    glm::vec4 R_a0;
    glm::vec4 U_b0;
    glm::vec4 L_texel;
    glm::vec4 map; ///< width, height, d_min, d_range
};
static_assert(sizeof(LightSpaceGpu) == 64);

/// One caster vertex as the sun rasters read it (vertex binding 0; 56 bytes, tightly packed):
/// position and wind pivot relative to the module's local origin (a mesh placed once) or in
/// the mesh's own space (an instanced one), the normal, the UV, and the wind's branch weight,
/// flutter weight and phase (shaders/common/wind.glsl). The layout of a host's own vertex
/// buffer (Module::use_host_vertices, Module::vertex_records).
struct CasterVertexGpu {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec3 pivot;
    glm::vec3 wind;
};
static_assert(sizeof(CasterVertexGpu) == 56);

/// shaders/common/caster_instance.glsl: one copy of an instanced caster mesh (vertex binding
/// 1, per instance; 52 bytes, tightly packed): the rows of its transform (world = M * local),
/// the translation (w) relative to the module's local origin, and its wind phase in [0, 1).
/// The layout of a host's own instance buffer (Module::use_host_instances,
/// Module::instance_record).
struct InstanceGpu {
    glm::vec4 rows[3];
    float wind_phase = 0.0f;
};
static_assert(sizeof(InstanceGpu) == 52);

/// shaders/common/cascade_bindings.glsl: CascadeLevelGpu (128 bytes), one cascade level as the
/// per-position evaluator reads it (ViewFrame::shader_levels).
struct CascadeLevelGpu {
    LightSpaceGpu ls;
    float margin = 0;             ///< texels at the map's edge whose V is not valid (the kernels' reach)
    float blend = 0;              ///< texels over which a level fades into the next coarser one
    float uniform_visibility = 0; ///< >= 0: the level was skipped and V is this everywhere in it
    /// Metres over which a view level fades into the next before `reach`'s distance (0: no
    /// distance fade, the map's edge alone: a ground map, the far field).
    float reach_blend = 0;
    /// layered's height slabs (LevelFrame::slab_maps), level 0 only: lowest caster height,
    /// slabs per metre, slab count (0: none; off-ground receivers read the sun map), 0.
    glm::vec4 slabs{0.0f};
    /// Receivers off the ground (OffGroundKernel): blocker-search taps, filter taps (0: hard,
    /// the transmittance above the receiver at its own position), 0, 0.
    glm::vec4 off_ground{16.0f, 64.0f, 0.0f, 0.0f};
    /// A view level holds what lies within a distance of the eye: the eye (local x, y, z) and
    /// that distance in metres. Its blend band is a shell around the eye, so turning the
    /// camera moves no band and a position's level never depends on where the camera looks.
    glm::vec4 reach{0.0f};
};
static_assert(sizeof(CascadeLevelGpu) == 128);

/// shaders/common/wind.glsl: WindGpu (32 bytes). make_wind_gpu (settings.hpp) fills it.
struct WindGpu {
    glm::vec4 dir_strength{1, 0, 0, 0}; ///< dir.x, dir.z, strength, flutter
    glm::vec4 time_gust{0, 6, 0, 0};    ///< wrapped time, gust cycles per period
    /// Still wind: wind.glsl returns every caster's rest position, whatever the time and
    /// direction. The one still-wind rule: still frames repeat bit for bit.
    bool still() const { return dir_strength.z == 0.0f; }
    bool operator==(const WindGpu&) const = default;
};
static_assert(sizeof(WindGpu) == 32);

} // namespace kmr
