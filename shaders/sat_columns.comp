#version 460
// Summed-area table, step 2: prefix sums of the row sums down each column. uint32 sums
// may wrap; box differences stay exact (see common/sun_kernel.glsl).
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32ui) uniform readonly uimage2D row_sums;
layout(set = 0, binding = 1, rgba32ui) uniform writeonly uimage2D sat;

void main() {
    int x = int(gl_GlobalInvocationID.x);
    ivec2 size = imageSize(row_sums);
    if (x >= size.x) return;
    uvec4 sum = uvec4(0);
    for (int y = 0; y < size.y; ++y) {
        sum += imageLoad(row_sums, ivec2(x, y));
        imageStore(sat, ivec2(x, y), sum);
    }
}
