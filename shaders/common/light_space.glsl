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

// Continuous texel coordinates (texel centres at +0.5) of lateral (a, b).
vec2 light_to_texel(LightSpaceGpu ls, vec2 ab) {
    return vec2(ab.x - ls.R_a0.w, ls.U_b0.w - ab.y) / ls.L_texel.w;
}

// Lateral (a, b) of the centre of texel `texel`.
vec2 texel_centre(LightSpaceGpu ls, ivec2 texel) {
    return vec2(ls.R_a0.w + (float(texel.x) + 0.5) * ls.L_texel.w,
                ls.U_b0.w - (float(texel.y) + 0.5) * ls.L_texel.w);
}

// Depth along L of the ground point (y = 0) on the ray through lateral (a, b). The local
// origin lies on the ground and R is horizontal, so only b contributes.
float ground_depth(LightSpaceGpu ls, vec2 ab) {
    return -(ab.x * ls.R_a0.y + ab.y * ls.U_b0.y) / ls.L_texel.y;
}

#endif
