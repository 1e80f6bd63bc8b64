// How the cascade levels share a position: each holds it fully inside, fading out over its
// blend band before the margin where its V stops being valid; the finer level takes what it
// holds and the coarser ones the rest. The one weighting, read by komorebi_cascades.glsl and by
// view_tiles.comp, which marks what the view will sample.
#ifndef KOMOREBI_CASCADE_BLEND_GLSL
#define KOMOREBI_CASCADE_BLEND_GLSL

#include "cascade_bindings.glsl"

// How much level `lv` holds the position at light coordinates l: 1 inside, fading to 0
// over `blend` texels before the margin where its V stops being valid.
float komorebi_level_weight(CascadeLevelGpu lv, vec3 l) {
    vec2 t = light_to_texel(lv.ls, l.xy);
    vec2 size = lv.ls.map.xy;
    float inside = min(min(t.x, size.x - t.x), min(t.y, size.y - t.y)) - lv.margin;
    float depth = l.z - lv.ls.map.z;
    if (depth < 0.0 || depth > lv.ls.map.w) return 0.0; // outside the map's depth range
    return clamp(inside / lv.blend, 0.0, 1.0);
}

// The share of V that level lv gives at light coordinates l out of what the finer levels
// left (`left`, lowered by it): the one weighting of the levels, read by
// komorebi_cascade_visibility and by view_tiles.comp, which marks what it will sample.
float komorebi_take_share(CascadeLevelGpu lv, vec3 l, inout float left) {
    float w = komorebi_level_weight(lv, l) * left;
    if (w > 0.0) left -= w;
    return w;
}

#endif
