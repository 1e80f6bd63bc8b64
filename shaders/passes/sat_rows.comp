#version 460
// Summed-area table, step 1: quantises each sun-map texel (T, opacity w, w x the casters'
// height above the ground along L) to 16-bit fixed point and writes
// the prefix sums along each row: all three channels for the columns pass, and T's alone,
// packed, for the sat kernel's span taps (a 4-byte buffer load instead of a 16-byte image
// load, the kernel's inner loop). One invocation per row; row sums in the banded layout
// of sat_layout.glsl.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
#include "sat_layout.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D sun_map;
layout(set = 0, binding = 1, rgba32ui) uniform writeonly uimage2D row_sums;
layout(set = 0, binding = 2, std430) writeonly buffer RowT { uint row_t[]; }; // y * width + x

layout(push_constant) uniform PushBlock { RowSumsPush pc; };

void main() {
    int y = int(gl_GlobalInvocationID.x);
    ivec2 size = imageSize(sun_map);
    if (y >= size.y) return;
    uvec4 sum = uvec4(0);
    for (int x = 0; x < size.x; ++x) {
        vec4 s = imageLoad(sun_map, ivec2(x, y));
        float w = min(s.y, 1.0);
        // The casters' height above the ground along L on this texel's ray: a spot's size
        // is set by its gap's own distance to the ground, wherever the receiver is, so a
        // tilted plate (a low sun) gives one t across it however a hole cuts its texels.
        float d_ground = ground_depth(pc.ls, texel_centre(pc.ls, ivec2(x, y))) - pc.ls.map.z;
        float t = s.y > 0.0 ? clamp((s.x / s.y - d_ground) / pc.ls.map.w, 0.0, 1.0) : 0.0;
        uvec4 q = uvec4(round(clamp(s.w, 0.0, 1.0) * 65535.0), round(w * 65535.0),
                        round(w * t * 65535.0), 0u);
        sum += q;
        imageStore(row_sums, row_sums_texel(ivec2(x, y), size), sum);
        row_t[y * size.x + x] = sum.x;
    }
}
