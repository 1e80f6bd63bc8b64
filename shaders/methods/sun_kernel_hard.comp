#version 460
// Hard visibility: every kernel is under half a texel, so V = T at the texel (no
// convolution, no summed-area table). T is rounded to the summed-area table's 16-bit fixed
// point, as the kernels read a texel's own T, so the skip rule that picks hard changes no V.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D sun_map;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D visibility;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(visibility)))) return;
    imageStore(visibility, p, vec4(round(clamp(imageLoad(sun_map, p).w, 0.0, 1.0) * 65535.0) / 65535.0));
}
