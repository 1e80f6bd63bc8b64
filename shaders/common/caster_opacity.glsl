// A caster fragment's opacity over its whole sun-map texel, for sun_map.frag and
// sun_layers.frag. An alpha-masked leaf is opaque where its texture's alpha reaches the
// cutoff; tested at the texel's centre alone, its outline would land on whole texels and
// every kernel would see it up to half a texel off. Instead the mask is tested at 4 points
// spread over the texel (the texel's footprint in the texture, from the UV derivatives) and
// the opacity is the share that passes: the texel's transmittance is the leaf's coverage
// of it, as the light through it is. docs/design.md#light-space.
//
// Before including: `base_color` (the material's texture) and the push block `pc` whose
// `material` is (alpha mode: 0 opaque, 1 mask, 2 blend; cutoff; base alpha; has texture).
#ifndef KOMOREBI_CASTER_OPACITY_GLSL
#define KOMOREBI_CASTER_OPACITY_GLSL

// Casters at or below the receiver plane (world height <= this, metres) shadow nothing: the
// ground itself. Every sun raster discards them.
const float kMinCasterHeight = 1e-3;

// Vulkan's standard 4-sample positions, about the texel's centre (8 points measured only
// 0.0004-0.0006 more accurate and cost the raster about twice as much).
const vec2 kCoverageOffsets[4] =
    vec2[4](vec2(-0.125, -0.375), vec2(0.375, -0.125), vec2(-0.375, 0.125), vec2(0.125, 0.375));

// The fragment's opacity in [0, 1]; 0: it casts nothing here (the caller discards it).
// du, dv: dFdx(uv), dFdy(uv), taken before any discard (derivatives need the whole quad).
float caster_opacity(vec2 uv, vec2 du, vec2 dv) {
    float alpha = pc.material.z;
    bool textured = pc.material.w > 0.5;
    if (pc.material.x == 1.0) { // mask
        if (!textured) return alpha >= pc.material.y ? 1.0 : 0.0;
        float passed = 0.0;
        for (int i = 0; i < 4; ++i) {
            vec2 o = kCoverageOffsets[i];
            passed += alpha * textureLod(base_color, uv + o.x * du + o.y * dv, 0.0).a >= pc.material.y ? 1.0 : 0.0;
        }
        return passed / 4.0;
    }
    if (pc.material.x == 2.0) // blend
        return clamp(textured ? alpha * textureLod(base_color, uv, 0.0).a : alpha, 0.0, 1.0);
    return 1.0;
}

#endif
