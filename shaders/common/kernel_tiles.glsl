// The kernels' early-out by tiles (sun_kernel_tiles.comp classifies, sun_kernel_sat.comp,
// sun_kernel_brute.comp and sun_kernel_layered_joint.comp read; view_tiles.comp marks the
// tiles a view's pixels read). A tile is one 8 x 8 workgroup of the kernel, so the
// kernels' local size must stay kTile x kTile. Push constant tiles_on = 1 turns it on; a
// kernel defines KOMOREBI_TILES_BINDING before including this to read the classes.
#ifndef KOMOREBI_KERNEL_TILES_GLSL
#define KOMOREBI_KERNEL_TILES_GLSL

const int kTile = 8;
const uint kTileMixed = 0u;  // run the kernel per texel
const uint kTileOpen = 1u;   // every footprint holds T = 1 only: V = 1 exactly
const uint kTileOpaque = 2u; // every footprint holds T = 0 only: V = 0 exactly
const uint kTileUnseen = 3u; // no pixel of the view reads this tile's V (view_tiles.comp): not written

#ifdef KOMOREBI_TILES_BINDING
layout(set = 0, binding = KOMOREBI_TILES_BINDING, r32ui) uniform readonly uimage2D tiles;

// This workgroup's class, the same for all its invocations; kTileMixed when off.
uint tile_class() { return pc.tiles_on != 0 ? imageLoad(tiles, ivec2(gl_WorkGroupID.xy)).x : kTileMixed; }
#endif

#endif
