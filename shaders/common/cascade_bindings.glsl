// The cascades' bindings as komorebi_cascades.glsl reads them: the levels' storage buffer
// (kmr::CascadeLevelGpu each, the far field's entry last), then each level's V, sun map and
// nearest depths, the far field, and level 0's
// height slab maps when KOMOREBI_CASCADE_SLAB_BINDING is defined. Included by
// komorebi_cascades.glsl and view_tiles.comp, after KOMOREBI_CASCADE_BINDING is defined.
#ifndef KOMOREBI_CASCADE_BINDINGS_GLSL
#define KOMOREBI_CASCADE_BINDINGS_GLSL

#include "komorebi/limits.h"
#include "light_space.glsl"


#ifndef KOMOREBI_CASCADE_SET
#define KOMOREBI_CASCADE_SET 0
#endif
#ifndef KOMOREBI_CASCADE_BINDING
#error "define KOMOREBI_CASCADE_BINDING, the first of the cascades' 5 bindings"
#endif

// One cascade level (kmr::CascadeLevelGpu, 128 bytes).
struct CascadeLevelGpu {
    LightSpaceGpu ls;
    float margin;             // texels at the map's edge whose V is not valid (the kernels' reach)
    float blend;              // texels over which a level fades into the next coarser one
    float uniform_visibility; // >= 0: the level was skipped and V is this everywhere in it
    float reach_blend;        // metres over which a view level fades out before reach.w (0: none)
    vec4 slabs; // level 0's height slabs: lowest caster height, slabs per metre, count (0: none)
    vec4 off_ground; // receivers off the ground: blocker-search taps, filter taps (0: hard), 0, 0
    vec4 reach;      // a view level: the eye (local xyz) and the distance it holds (w, metres)
};

layout(std430, set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING) readonly buffer KomorebiLevels {
    CascadeLevelGpu komorebi_level[];
};
// Each level's V (bilinear), sun map and nearest depths (nearest), all clamped to edge, as
// arrays. They are read at constant indices only (komorebi_cascades.glsl selects by level):
// indexing by a variable needs shaderSampledImageArrayDynamicIndexing, which lavapipe lacks.
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 1) uniform sampler2D komorebi_visibility[KOMOREBI_MAX_LEVELS];
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 2) uniform sampler2D komorebi_sun_map[KOMOREBI_MAX_LEVELS];
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 3) uniform sampler2D komorebi_nearest[KOMOREBI_MAX_LEVELS];
// The far field past the last level (bilinear, clamped to edge): the canopy's mean
// transmittance for ground receivers, through the levels buffer's entry after the levels.
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_BINDING + 4) uniform sampler2D komorebi_far_field;

#ifdef KOMOREBI_CASCADE_SLAB_BINDING
// Level 0's slab maps as bindings of their own: a receiver reads the slabs above its own height,
// a slab index that varies from pixel to pixel (an array would need non-uniform indexing).
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 0) uniform sampler2D komorebi_slab0;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 1) uniform sampler2D komorebi_slab1;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 2) uniform sampler2D komorebi_slab2;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 3) uniform sampler2D komorebi_slab3;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 4) uniform sampler2D komorebi_slab4;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 5) uniform sampler2D komorebi_slab5;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 6) uniform sampler2D komorebi_slab6;
layout(set = KOMOREBI_CASCADE_SET, binding = KOMOREBI_CASCADE_SLAB_BINDING + 7) uniform sampler2D komorebi_slab7;
#endif

#endif
