// Dappled sun visibility for any receiver's shader: #include "komorebi_visibility.glsl"
// (installed to share/komorebi/glsl with light_space.glsl, which it includes).
//
// Bind the module's visibility image (light space, R32F) as a sampler2D with bilinear
// filtering and CLAMP_TO_EDGE, and fill a LightSpaceGpu from kmr::pack(frame.ls).
// Positions are relative to the module's local origin (the GpuScene / LightSpace origin).
#ifndef KOMOREBI_VISIBILITY_GLSL
#define KOMOREBI_VISIBILITY_GLSL

#include "light_space.glsl"

// Texture coordinates of a local-space position in the visibility map; outside [0, 1]
// the module knows of no caster on the position's sun ray.
vec2 komorebi_visibility_uv(LightSpaceGpu ls, vec3 local_position) {
    return light_to_texel(ls, to_light(ls, local_position).xy) / ls.map.xy;
}

// V in [0, 1] for a receiver on the ground plane the module was fitted to: the
// radiance-weighted share of the sun's shape its occluders leave visible. Multiply the
// sun's irradiance by V * max(0, dot(n, L)).
float komorebi_ground_visibility(LightSpaceGpu ls, sampler2D visibility, vec3 local_position) {
    vec2 uv = komorebi_visibility_uv(ls, local_position);
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
    return texture(visibility, uv).r;
}

#endif
