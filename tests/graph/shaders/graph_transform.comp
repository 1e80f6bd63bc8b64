#version 460
// out = 2 * in + 1 on r32f storage images (imageLoad -> imageStore), for the executor tests.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D src;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D dst;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(dst)))) return;
    imageStore(dst, p, vec4(2.0 * imageLoad(src, p).r + 1.0));
}
