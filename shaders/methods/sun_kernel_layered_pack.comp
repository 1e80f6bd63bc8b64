#version 460
// layered: every slab's transmittance at a texel in one texel, 16-bit fixed point (the SAT's
// precision), two slabs a word: the joint integral reads T of each partial slab at each of
// its points, and one load of this image replaces a branch over eight slab maps, every case
// of which a CPU driver runs (docs/design.md#branches-on-a-cpu-driver). Slabs past the
// plan's count are bound to slab 0 and packed unread.
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D map0;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D map1;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D map2;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D map3;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D map4;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D map5;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D map6;
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D map7;
layout(set = 0, binding = 8, rgba32ui) uniform writeonly uimage2D packed_t; // slabs (0, 1), (2, 3), (4, 5), (6, 7)

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(packed_t)))) return;
    imageStore(packed_t, p,
               uvec4(packUnorm2x16(vec2(imageLoad(map0, p).w, imageLoad(map1, p).w)),
                     packUnorm2x16(vec2(imageLoad(map2, p).w, imageLoad(map3, p).w)),
                     packUnorm2x16(vec2(imageLoad(map4, p).w, imageLoad(map5, p).w)),
                     packUnorm2x16(vec2(imageLoad(map6, p).w, imageLoad(map7, p).w))));
}
