#pragma once
// CPU mirrors of the structs in shaders/common/*.glsl, packed as std430/push constants.

#include "komorebi/light_space.hpp"

#include <glm/glm.hpp>

namespace kmr {

/// shaders/common/light_space.glsl: LightSpaceGpu (64 bytes).
struct LightSpaceGpu {
    glm::vec4 R_a0;
    glm::vec4 U_b0;
    glm::vec4 L_texel;
    glm::vec4 map; ///< width, height, d_min, d_range
};
static_assert(sizeof(LightSpaceGpu) == 64);

/// Packs the light space in float; positions on the GPU are relative to ls.origin.
inline LightSpaceGpu pack(const LightSpace& ls) {
    return {glm::vec4(glm::vec3(ls.R), float(ls.a0)), glm::vec4(glm::vec3(ls.U), float(ls.b0)),
            glm::vec4(glm::vec3(ls.L), float(ls.texel)),
            glm::vec4(float(ls.width), float(ls.height), float(ls.d_min), float(ls.d_max - ls.d_min))};
}

/// shaders/common/komorebi_cascades.glsl: CascadeLevelGpu (96 bytes), one cascade level as
/// the per-position evaluator reads it (ViewFrame::shader_levels).
struct CascadeLevelGpu {
    LightSpaceGpu ls;
    float margin = 0;             ///< texels at the map's edge whose V is not valid (the kernels' reach)
    float blend = 0;              ///< texels over which a level fades into the next coarser one
    float uniform_visibility = 0; ///< >= 0: the level was skipped and V is this everywhere in it
    float pad0 = 0;
    /// layered's height slabs (DappledFrame::slab_maps), level 0 only: lowest caster height,
    /// slabs per metre, slab count (0: none; off-ground receivers read the sun map), 0.
    glm::vec4 slabs{0.0f};
};
static_assert(sizeof(CascadeLevelGpu) == 96);

/// shaders/common/wind.glsl: WindGpu (32 bytes).
struct WindGpu {
    glm::vec4 dir_strength{1, 0, 0, 0}; ///< dir.x, dir.z, strength, flutter
    glm::vec4 time_gust{0, 6, 0, 0};    ///< wrapped time, gust cycles per period
};
static_assert(sizeof(WindGpu) == 32);

} // namespace kmr
