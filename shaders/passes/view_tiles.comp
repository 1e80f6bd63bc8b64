#version 460
// view_tiles: which 8 x 8 tiles of each cascade level's V the view will read. A
// level's map covers the light footprint of the view's slice between the casters' heights,
// but only ground pixels read V, and each only from the levels the finer ones leave it to
// (the weights komorebi_cascade_visibility sums): the rest of the map needs no kernel.
// Clear mode writes kTileUnseen to every tile of the marked levels; mark mode runs per
// pixel and writes kTileMixed to the tiles of the four texels its bilinear read takes in
// each level it reads (a hundredth of a texel wider each way: a sampler rounds positions to
// its own sub-texel precision). kernel.tiles then classifies the marked tiles only, and
// the kernels skip the rest (kernel_tiles.glsl).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
#define KOMOREBI_CASCADE_SET 0
#define KOMOREBI_CASCADE_BINDING 5 // the levels buffer; the bindings of its maps are not read
#include "kernel_tiles.glsl"
#include "komorebi_cascades.glsl"
#include "view_depth.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D view_depth; // nearest
// Separate bindings rather than an array: constant indices need no dynamic-indexing feature.
layout(set = 0, binding = 1, r32ui) uniform writeonly uimage2D view_tiles0;
layout(set = 0, binding = 2, r32ui) uniform writeonly uimage2D view_tiles1;
layout(set = 0, binding = 3, r32ui) uniform writeonly uimage2D view_tiles2;
layout(set = 0, binding = 4, r32ui) uniform writeonly uimage2D view_tiles3;
// Binding 5: the levels (komorebi_cascades.glsl).

layout(push_constant) uniform PushBlock { ViewTilesPush pc; };

void store(int k, ivec2 tile, uint value) {
    if (k == 0) imageStore(view_tiles0, tile, uvec4(value));
    else if (k == 1) imageStore(view_tiles1, tile, uvec4(value));
    else if (k == 2) imageStore(view_tiles2, tile, uvec4(value));
    else imageStore(view_tiles3, tile, uvec4(value));
}

ivec2 grid_size(int k) {
    return k == 0 ? imageSize(view_tiles0) : k == 1 ? imageSize(view_tiles1) : k == 2 ? imageSize(view_tiles2)
                                                                                      : imageSize(view_tiles3);
}

bool marked(int k) { return (pc.marked_levels & (1 << k)) != 0; }

void main() {
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    if (pc.clear == 1) {
        for (int k = 0; k < pc.levels; ++k)
            if (marked(k) && all(lessThan(q, grid_size(k)))) store(k, q, kTileUnseen);
        return;
    }
    ivec2 size = textureSize(view_depth, 0);
    if (any(greaterThanEqual(q, size))) return;
    bool surface;
    vec3 p = komorebi_view_position(view_depth, pc.inverse_view_proj, pc.reversed_z, q, size, surface);
    // Off the ground a pixel reads the sun map and nearest depths, not V.
    if (!surface || !komorebi_on_ground(p)) return;
    // The levels' shares as komorebi_cascade_visibility takes them, finest first.
    float left = 1.0;
    for (int k = 0; k < pc.levels && left > 0.0; ++k) {
        CascadeLevelGpu lv = komorebi_level[k];
        vec3 l = to_light(lv.ls, p);
        if (komorebi_take_share(lv, p, l, left) <= 0.0 || !marked(k)) continue;
        vec2 t = light_to_texel(lv.ls, l.xy);
        ivec2 last = grid_size(k) - 1;
        ivec2 lo = clamp(ivec2(floor(t - 0.51)) / kTile, ivec2(0), last);
        ivec2 hi = clamp(ivec2(floor(t + 0.51)) / kTile, ivec2(0), last);
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x)
                store(k, ivec2(x, y), kTileMixed);
    }
}
