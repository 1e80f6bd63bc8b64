// A host depth buffer back to positions: shared by view_visibility.comp, which shades the
// pixels, and view_tiles.comp, which marks the sun-map tiles they will read.
#ifndef KOMOREBI_VIEW_DEPTH_GLSL
#define KOMOREBI_VIEW_DEPTH_GLSL

// Whether a depth value is a surface (not the far plane, where the sky is).
bool komorebi_is_surface(float depth, int reversed_z) { return reversed_z == 1 ? depth > 0.0 : depth < 1.0; }

// The point at `depth` under the centre of pixel q: `inverse_view_proj` takes clip
// (x, y, depth, 1) to local homogeneous coordinates.
vec3 komorebi_unproject(mat4 inverse_view_proj, ivec2 q, ivec2 size, float depth) {
    vec2 ndc = (vec2(q) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec4 h = inverse_view_proj * vec4(ndc, depth, 1.0);
    return h.xyz / h.w;
}

// The position (relative to the local origin) the pixel at integer coordinates q sees,
// clamped to the view, and whether it is a surface.
vec3 komorebi_view_position(sampler2D depth_buffer, mat4 inverse_view_proj, int reversed_z, ivec2 q, ivec2 size,
                            out bool surface) {
    q = clamp(q, ivec2(0), size - 1);
    float depth = texelFetch(depth_buffer, q, 0).r;
    surface = komorebi_is_surface(depth, reversed_z);
    return komorebi_unproject(inverse_view_proj, q, size, depth);
}

#endif
