#version 460
// Summed-area table, step 2: prefix sums of the row sums down each column. uint32 sums
// may wrap; box differences stay exact (see common/sun_kernel.glsl). T's sums also go
// to a packed buffer for the sat kernel's strips.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32ui) uniform readonly uimage2D row_sums;
layout(set = 0, binding = 1, rgba32ui) uniform writeonly uimage2D sat;
layout(set = 0, binding = 2, std430) writeonly buffer SatT { uint sat_t[]; }; // T alone, y * width + x

void main() {
    int x = int(gl_GlobalInvocationID.x);
    ivec2 size = imageSize(row_sums);
    if (x >= size.x) return;
    uvec4 sum = uvec4(0);
    for (int y = 0; y < size.y; ++y) {
        sum += imageLoad(row_sums, ivec2(x, y));
        imageStore(sat, ivec2(x, y), sum);
        sat_t[y * size.x + x] = sum.x;
    }
}
