#version 460
// sat: the sun shape as row spans (binary shapes exactly; graded shapes as weighted iso
// layers) summed over row prefix sums, two taps a span; kernels wider than
// kRowSpansUpToRadius as a fixed number of strips, SAT boxes of four taps (spans.hpp). A receiver whose whole kernel
// footprint is open or opaque is answered by one O(1) box sum of the SAT. Fractional
// radii blend the tables of the two nearest whole radii. Tiles that kernel.tiles found
// uniform write V = 0 or 1 and stop (kernel_tiles.glsl).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { ReceiverKernelPush pc; };
#include "sun_kernel.glsl"
#define KOMOREBI_TILES_BINDING 6
#include "kernel_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

const float kSingleTableFraction = 1.0 / 64.0;

layout(set = 0, binding = 1, std430) readonly buffer RowT { uint row_t[]; }; // T's row prefix sums, y * width + x
layout(set = 0, binding = 2, std430) readonly buffer Offsets { int span_offsets[]; };
layout(set = 0, binding = 3, std430) readonly buffer Spans { ivec4 spans[]; };   // dy0, x0, x1, dy1
layout(set = 0, binding = 4, std430) readonly buffer Weights { float span_weights[]; };
layout(set = 0, binding = 5, r32f) uniform writeonly image2D visibility;
layout(set = 0, binding = 7, std430) readonly buffer SatT { uint sat_t[]; };  // T's 2D SAT, sat_t_index()

// Prefix sums with x, y already clamped to the map's last column / row; -1 reads 0.
uint row_prefix(int x, int y) { return x < 0 ? 0u : row_t[y * map_size().x + x]; }
uint sat_t_at(int x, int y) { return x < 0 || y < 0 ? 0u : sat_t[sat_t_index(ivec2(x, y), map_size())]; }

// V for the kernel of whole radius `radius`, normalised by the weight that fell inside
// the map. A span is one row (two row-prefix reads) or, for large kernels, a strip of
// rows (a SAT box, four reads). Open sky gives num == den bit for bit, so V = 1 exactly.
float spans_visibility(ivec2 p, int radius) {
    float num = 0.0, den = 0.0;
    ivec2 last = map_size() - 1;
    for (int i = span_offsets[radius]; i < span_offsets[radius + 1]; ++i) {
        ivec4 s = spans[i];
        int y0 = max(p.y + s.x, 0), y1 = min(p.y + s.w, last.y);
        int x0 = max(p.x + s.y, 0), x1 = min(p.x + s.z, last.x);
        if (y1 < y0 || x1 < x0) continue;
        uint sum;
        if (s.x == s.w) {
            sum = row_prefix(x1, y0) - row_prefix(x0 - 1, y0);
        } else { // uint32 wrap-around: exact while a box holds at most 65536 texels
            sum = sat_t_at(x1, y1) - sat_t_at(x0 - 1, y1) - sat_t_at(x1, y0 - 1) + sat_t_at(x0 - 1, y0 - 1);
        }
        uint full = uint(x1 - x0 + 1) * uint(y1 - y0 + 1) * 65535u;
        num += span_weights[i] * float(sum);
        den += span_weights[i] * float(full);
    }
    return den > 0.0 ? num / den : 0.0;
}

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
        int r0 = min(int(floor(rc.radius)), pc.table_radius - 1);
        float f = clamp(rc.radius - float(r0), 0.0, 1.0);
        int reach = r0 + 1;
        ivec2 lo = p - reach, hi = p + reach;
        uint t_sum = box_sum(lo, hi).x;
        uint full = box_area(lo, hi) * 65535u;
        if (t_sum == 0u) {
            v = 0.0;
        } else if (t_sum == full) {
            v = 1.0;
        } else {
            // Within 1/64 of a whole radius one table does (V moves by < 1/64 of the two
            // tables' difference, under a display step), and a kernel costs half.
            if (f <= kSingleTableFraction) {
                v = spans_visibility(p, r0);
            } else if (f >= 1.0 - kSingleTableFraction) {
                v = spans_visibility(p, r0 + 1);
            } else {
                v = mix(spans_visibility(p, r0), spans_visibility(p, r0 + 1), f);
            }
        }
    }
    imageStore(visibility, p, vec4(v));
}
