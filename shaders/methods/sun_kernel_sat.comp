#version 460
// sat: the shape's row spans over T's prefix sums (sun_spans.glsl). A receiver whose whole
// kernel footprint is open or opaque is answered by one O(1) box sum of the SAT. Tiles
// that kernel.tiles found uniform write V = 0 or 1 and stop (kernel_tiles.glsl).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { ReceiverKernelPush pc; };
#include "sun_kernel.glsl"
#define KOMOREBI_TILES_BINDING 6
#include "kernel_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, std430) readonly buffer RowT { uint row_t[]; }; // T's row prefix sums, y * width + x
layout(set = 0, binding = 5, r32f) uniform writeonly image2D visibility;
layout(set = 0, binding = 7, std430) readonly buffer SatT { uint sat_t[]; };  // T's 2D SAT, sat_t_index()

// Prefix sums with x, y already clamped to the map's last column / row; -1 reads 0.
uint row_prefix(int x, int y) { return x < 0 ? 0u : row_t[y * map_size().x + x]; }
uint sat_t_at(int x, int y) { return x < 0 || y < 0 ? 0u : sat_t[sat_t_index(ivec2(x, y), map_size())]; }

// What the span kernel sums over (sun_spans.glsl): the packed T-only prefix sums.
uint spans_row_sum(int x0, int x1, int y) { return row_prefix(x1, y) - row_prefix(x0 - 1, y); }
uint spans_box_sum(int x0, int y0, int x1, int y1) {
    return sat_t_at(x1, y1) - sat_t_at(x0 - 1, y1) - sat_t_at(x1, y0 - 1) + sat_t_at(x0 - 1, y0 - 1);
}
#define KOMOREBI_SPANS_BINDING 2
#include "sun_spans.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    uint tile = tile_class();
    if (tile == kTileUnseen) return; // the view reads no texel of it: V stays unwritten
    if (tile != kTileMixed) { // a uniform tile: exact, and the whole workgroup stops here
        imageStore(visibility, p, vec4(tile == kTileOpen ? 1.0 : 0.0));
        return;
    }
    Receiver rc = receiver_at(p);
    float v;
    if (rc.open || rc.radius < 0.5) {
        v = float(box_sum(p, p).x) / kFixedOne;
    } else {
        int reach = min(int(floor(rc.radius)), pc.table_radius - 1) + 1;
        ivec2 lo = p - reach, hi = p + reach;
        uint t_sum = box_sum(lo, hi).x;
        uint full = box_area(lo, hi) * 65535u;
        v = t_sum == 0u ? 0.0 : t_sum == full ? 1.0 : blended_spans_visibility(p, rc.radius);
    }
    imageStore(visibility, p, vec4(v));
}
