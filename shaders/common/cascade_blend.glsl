// How the cascade levels share a position: a view level holds what lies within its distance
// of the eye, fading out over a shell just inside that distance (world-fixed under a turn of
// the camera: where the camera looks never moves a band); any map also fades out over its
// blend band before the margin where its V stops being valid (a view level's window holds
// its whole distance, so only positions the view does not see meet that edge). The finer
// level takes what it holds and the coarser ones the rest. The one weighting, read by komorebi_cascades.glsl and by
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

// The same at the local position p: for a view level, also the shell before its distance.
float komorebi_level_weight_at(CascadeLevelGpu lv, vec3 p, vec3 l) {
    float w = komorebi_level_weight(lv, l);
    if (lv.reach_blend > 0.0) w = min(w, clamp((lv.reach.w - distance(p, lv.reach.xyz)) / lv.reach_blend, 0.0, 1.0));
    return w;
}

// The share of V that level lv gives at local position p (light coordinates l) out of what the finer levels
// left (`left`, lowered by it): the one weighting of the levels, read by
// komorebi_cascade_visibility and by view_tiles.comp, which marks what it will sample.
float komorebi_take_share(CascadeLevelGpu lv, vec3 p, vec3 l, inout float left) {
    float w = komorebi_level_weight_at(lv, p, l) * left;
    if (w > 0.0) left -= w;
    return w;
}

#endif
