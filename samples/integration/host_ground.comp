#version 460
// A host engine's own ground shader: reads Komorebi's visibility through the public GLSL
// include and shades a ground raster (row 0 = north edge) into an RGBA8 image.
#extension GL_GOOGLE_include_directive : require
#include "komorebi_visibility.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D visibility;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D target;

layout(push_constant) uniform Push {
    LightSpaceGpu ls;
    vec4 rect; // x0, z0, x1, z1 relative to the module's local origin
    vec4 sun;  // irradiance factor (0 when the sun is down), n.L for the ground, 0, 0
} pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (any(greaterThanEqual(p, size))) return;
    vec2 f = (vec2(p) + 0.5) / vec2(size);
    vec3 position = vec3(mix(pc.rect.x, pc.rect.z, f.x), 0.0, mix(pc.rect.y, pc.rect.w, f.y));
    float v = pc.sun.x > 0.0 ? komorebi_ground_visibility(pc.ls, visibility, position) : 0.0;
    vec3 grass = vec3(0.32, 0.42, 0.18);
    vec3 lit = grass * (0.35 + 2.2 * pc.sun.x * pc.sun.y * v);
    imageStore(target, p, vec4(lit / (1.0 + lit), 1.0));
}
