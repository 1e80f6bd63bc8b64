#version 460
// brute (the thesis's method, physically sized): at every receiver texel, gather the sun
// map over the rasterized sun shape scaled to the receiver's own kernel radius. O(r^2)
// taps; any shape. The quality yardstick for the fast methods. Tiles that kernel.tiles
// found uniform write V = 0 or 1 and stop (kernel_tiles.glsl).
#extension GL_GOOGLE_include_directive : require
#include "kernel_push.h"
layout(push_constant) uniform PushBlock { ReceiverKernelPush pc; };
#include "sun_kernel.glsl"
#define KOMOREBI_TILES_BINDING 4
#include "kernel_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1, rgba32f) uniform readonly image2D sun_map;
// The shape over its 2 alpha square (row 0 = zenith side), mipmapped so that each tap
// reads the shape averaged over one map texel.
layout(set = 0, binding = 2) uniform sampler2D shape;
layout(set = 0, binding = 3, r32f) uniform writeonly image2D visibility;

float transmittance(ivec2 p) { return imageLoad(sun_map, clamp(p, ivec2(0), map_size() - 1)).w; }

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, map_size()))) return;
    uint tile = tile_class();
    if (tile == kTileUnseen) return; // the view reads no texel of it: V stays unwritten
    if (tile != kTileMixed) { // a uniform tile: exact, and the whole workgroup stops here
        imageStore(visibility, p, vec4(tile == kTileOpen ? 1.0 : 0.0));
        return;
    }
    Receiver rc = receiver_at(p);
    float v;
    if (rc.open || rc.radius < 0.5) {
        v = transmittance(p); // hard shadow is exact enough below half a texel
    } else {
        float r = rc.radius;
        int reach = int(ceil(r + 0.5));
        float lod = log2(float(textureSize(shape, 0).x) / (2.0 * r));
        float sum = 0.0, weight = 0.0;
        for (int dy = -reach; dy <= reach; ++dy) {
            for (int dx = -reach; dx <= reach; ++dx) {
                vec2 uv = vec2(0.5) + vec2(dx, dy) / (2.0 * r);
                if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) continue;
                float w = textureLod(shape, uv, lod).r;
                sum += w * transmittance(p + ivec2(dx, dy));
                weight += w;
            }
        }
        v = weight > 0.0 ? sum / weight : 0.0;
    }
    imageStore(visibility, p, vec4(v));
}
