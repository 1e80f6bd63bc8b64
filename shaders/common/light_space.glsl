// The sun-map frame (kmr::LightSpace, komorebi/results.hpp; fitted in engine/komorebi/src/plan/light_space.hpp) as the shaders see it. Positions
// are relative to the local origin. Columns grow along +R, rows along -U.
#ifndef KOMOREBI_LIGHT_SPACE_GLSL
#define KOMOREBI_LIGHT_SPACE_GLSL

struct LightSpaceGpu {
    vec4 R_a0;    // R.xyz, a0 (lateral metres of the map's left edge)
    vec4 U_b0;    // U.xyz, b0 (lateral metres of the map's top edge)
    vec4 L_texel; // L.xyz, texel size in metres
    vec4 map;     // width, height (texels), d_min, d_range (metres along L)
};

// Lateral (a, b) and depth d of a local-space point.
vec3 to_light(LightSpaceGpu ls, vec3 p) {
    return vec3(dot(p, ls.R_a0.xyz), dot(p, ls.U_b0.xyz), dot(p, ls.L_texel.xyz));
}

// Continuous texel coordinates (texel centres at +0.5) of lateral (a, b): in texels from the
// local origin less the corner's whole texels (see texel_centre), so that a position's
// coordinates in two windows differ by whole texels, as far as float allows.
vec2 light_to_texel(LightSpaceGpu ls, vec2 ab) {
    vec2 corner = round(vec2(ls.R_a0.w, ls.U_b0.w) / ls.L_texel.w);
    return vec2(ab.x / ls.L_texel.w - corner.x, corner.y - ab.y / ls.L_texel.w);
}

// Lateral (a, b) of the centre of texel `texel`. a0 and b0 are whole texels from the local
// origin: counted from there in whole numbers (exact in float), a texel's centre is the same
// number in every window that holds it, so a moving window keeps what each texel computes.
vec2 texel_centre(LightSpaceGpu ls, ivec2 texel) {
    vec2 corner = round(vec2(ls.R_a0.w, ls.U_b0.w) / ls.L_texel.w);
    return vec2(corner.x + (float(texel.x) + 0.5), corner.y - (float(texel.y) + 0.5)) * ls.L_texel.w;
}

// The texel's place in the world: whole texels along R and -U from the local origin, the same
// in every window that holds it (a per-texel pattern keyed by it holds still as windows move).
ivec2 world_texel(LightSpaceGpu ls, ivec2 texel) {
    ivec2 corner = ivec2(round(vec2(ls.R_a0.w, -ls.U_b0.w) / ls.L_texel.w));
    return corner + texel;
}

// Depth along L of the ground point (y = 0) on the ray through lateral (a, b). The local
// origin lies on the ground and R is horizontal, so only b contributes.
float ground_depth(LightSpaceGpu ls, vec2 ab) {
    return -(ab.x * ls.R_a0.y + ab.y * ls.U_b0.y) / ls.L_texel.y;
}

#endif
