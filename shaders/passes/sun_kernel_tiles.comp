#version 460
// kernel.tiles: classifies each 8 x 8 tile of the sun map for the kernels' early-out. A tile
// is uniform when its footprint (the tile grown by the largest kernel reach any of its texels
// can have) holds only T = 1 or only T = 0: then every texel's V is exactly 1 or 0, whatever
// its radius. The SAT the kernels read anyway is the min/max pyramid here: over any box of
// at most 65536 texels (no uint32 wrap) sum(T) = 0 <=> max T = 0 and sum(T) = 65535 * area
// <=> min T = 1, exactly and in four taps. A tile the view does not read (its marks from
// view_tiles.comp, when bound) is kTileUnseen whatever it holds. One invocation per tile.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { ReceiverKernelPush pc; };
#include "sun_kernel.glsl"
#include "kernel_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, r32ui) uniform writeonly uimage2D tiles;
layout(set = 0, binding = 2, r32ui) uniform readonly uimage2D view_tiles; // kTileMixed or kTileUnseen

void main() {
    ivec2 tile = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(tile, imageSize(tiles)))) return;
    if (pc.view_tiles_on == 1 && imageLoad(view_tiles, tile).x == kTileUnseen) {
        imageStore(tiles, tile, uvec4(kTileUnseen));
        return;
    }
    ivec2 lo = tile * kTile, hi = min(lo + kTile - 1, map_size() - 1);
    // The ground depth is affine across the map, so the largest search radius of the tile
    // lies at a corner; +1 for fp rounding between texels, +1 because sat reads r0 + 1 and
    // brute ceil(r + 0.5). Kernel radii never exceed the table radius (pc.max_radius).
    int r = max(max(search_radius(lo), search_radius(hi)),
                max(search_radius(ivec2(lo.x, hi.y)), search_radius(ivec2(hi.x, lo.y))));
    int reach = min(r, int(pc.max_radius)) + 2;
    ivec2 flo = lo - reach, fhi = hi + reach;
    uint area = box_area(flo, fhi);
    uint cls = kTileMixed;
    if (area <= 65536u) {
        uint t = box_sum(flo, fhi).x;
        cls = t == 0u ? kTileOpaque : t == area * 65535u ? kTileOpen : kTileMixed;
    }
    imageStore(tiles, tile, uvec4(cls));
}
