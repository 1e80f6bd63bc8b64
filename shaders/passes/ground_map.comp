#version 460
// Resamples light-space visibility onto the ground raster of docs/design.md#ground-visibility-maps: pixel (i, j) has
// its centre at x = x0 + (i + 1/2)(x1 - x0)/W, z = z0 + (j + 1/2)(z1 - z0)/H, row 0 north.
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D visibility; // bilinear, clamp to edge
layout(set = 0, binding = 1, r32f) uniform writeonly image2D ground;

layout(push_constant) uniform PushBlock { GroundMapPush pc; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(ground);
    if (any(greaterThanEqual(p, size))) return;
    vec2 f = (vec2(p) + 0.5) / vec2(size);
    vec3 world = vec3(mix(pc.x0, pc.x1, f.x), 0.0, mix(pc.z0, pc.z1, f.y));
    vec2 texel = light_to_texel(pc.ls, to_light(pc.ls, world).xy);
    float v = texture(visibility, texel / pc.ls.map.xy).r;
    imageStore(ground, p, vec4(v * pc.sun_scale));
}
