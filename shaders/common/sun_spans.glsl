// The sat method's kernel: the sun's shape as row spans (binary shapes exactly; graded
// shapes as weighted iso layers; spans.hpp builds the tables) summed over prefix sums of
// T, two taps a span, kernels wider than kRowSpansUpToRadius as strips (SAT boxes of four
// taps). Shared by sun_kernel_sat.comp (and layered's slab by slab) and the layered joint
// pass, which evaluates it in place for a receiver with one partial slab.
//
// Before including: the push block `pc` (its table_radius), map_size() (sun_kernel.glsl),
// KOMOREBI_SPANS_BINDING (the first of the three span-table buffers) and
//   uint spans_row_sum(int x0, int x1, int y);          // T over row y, columns x0..x1
//   uint spans_box_sum(int x0, int y0, int x1, int y1); // T over the box
// on 16-bit fixed-point T (kFixedOne), both inside the map.
#ifndef KOMOREBI_SUN_SPANS_GLSL
#define KOMOREBI_SUN_SPANS_GLSL

layout(set = 0, binding = KOMOREBI_SPANS_BINDING, std430) readonly buffer Offsets { int span_offsets[]; };
layout(set = 0, binding = KOMOREBI_SPANS_BINDING + 1, std430) readonly buffer Spans { ivec4 spans[]; }; // dy0, x0, x1, dy1
layout(set = 0, binding = KOMOREBI_SPANS_BINDING + 2, std430) readonly buffer Weights { float span_weights[]; };

// Within 1/64 of a whole radius one table does (V moves by < 1/64 of the two tables'
// difference, under a display step), and a kernel costs half.
const float kSingleTableFraction = 1.0 / 64.0;

// V for the kernel of whole radius `radius`, normalised by the weight that fell inside
// the map. Open sky gives num == den bit for bit, so V = 1 exactly.
float spans_visibility(ivec2 p, int radius) {
    float num = 0.0, den = 0.0;
    ivec2 last = map_size() - 1;
    for (int i = span_offsets[radius]; i < span_offsets[radius + 1]; ++i) {
        ivec4 s = spans[i];
        int y0 = max(p.y + s.x, 0), y1 = min(p.y + s.w, last.y);
        int x0 = max(p.x + s.y, 0), x1 = min(p.x + s.z, last.x);
        if (y1 < y0 || x1 < x0) continue;
        // uint32 wrap-around: exact while a box holds at most 65536 texels
        uint sum = s.x == s.w ? spans_row_sum(x0, x1, y0) : spans_box_sum(x0, y0, x1, y1);
        uint full = uint(x1 - x0 + 1) * uint(y1 - y0 + 1) * 65535u;
        num += span_weights[i] * float(sum);
        den += span_weights[i] * float(full);
    }
    return den > 0.0 ? num / den : 0.0;
}

// V for a fractional radius (>= 0.5 texels): the tables of the two nearest whole radii,
// blended.
float blended_spans_visibility(ivec2 p, float radius) {
    int r0 = min(int(floor(radius)), pc.table_radius - 1);
    float f = clamp(radius - float(r0), 0.0, 1.0);
    if (f <= kSingleTableFraction) return spans_visibility(p, r0);
    if (f >= 1.0 - kSingleTableFraction) return spans_visibility(p, r0 + 1);
    return mix(spans_visibility(p, r0), spans_visibility(p, r0 + 1), f);
}

#endif
