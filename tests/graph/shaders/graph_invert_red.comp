#version 460
// Samples an rgba8 image (texelFetch, no sampler) and writes (1 - r, g, b, 1) to an rgba8
// storage image, for the executor's graphics -> compute test.
#extension GL_EXT_samplerless_texture_functions : require
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform texture2D src;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D dst;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(dst)))) return;
    vec4 c = texelFetch(src, p, 0);
    imageStore(dst, p, vec4(1.0 - c.r, c.g, c.b, 1.0));
}
