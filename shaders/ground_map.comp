#version 460
// Resamples light-space visibility onto the ground raster of docs/design.md#ground-visibility-maps: pixel (i, j) has
// its centre at x = x0 + (i + 1/2)(x1 - x0)/W, z = z0 + (j + 1/2)(z1 - z0)/H, row 0 north.
#extension GL_GOOGLE_include_directive : require
#include "light_space.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D visibility; // bilinear, clamp to edge
layout(set = 0, binding = 1, r32f) uniform writeonly image2D ground;

layout(push_constant) uniform Push {
    LightSpaceGpu ls;
    vec4 rect; // x0, z0, x1, z1 relative to the local origin
    vec4 scale; // sun factor (0 below the horizon or under a full eclipse), 0, 0, 0
} pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(ground);
    if (any(greaterThanEqual(p, size))) return;
    vec2 f = (vec2(p) + 0.5) / vec2(size);
    vec3 world = vec3(mix(pc.rect.x, pc.rect.z, f.x), 0.0, mix(pc.rect.y, pc.rect.w, f.y));
    vec2 texel = light_to_texel(pc.ls, to_light(pc.ls, world).xy);
    float v = texture(visibility, texel / pc.ls.map.xy).r;
    imageStore(ground, p, vec4(v * pc.scale.x));
}
