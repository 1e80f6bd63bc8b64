#version 460
// sun.layers: the sun map split into K height slabs, one target per slab, each in the sun
// map's format: (sum opacity * depth, sum opacity, 0, transmittance), rgb added and alpha
// multiplied. A fragment adds to its own slab's target and leaves the others unchanged
// (adds 0, multiplies by 1). Slabs are in height above the ground, not in depth along L:
// for a ground receiver t = h / sin e, so a slab of heights is a slab of kernel radii, and
// a horizontal plate is never cut into pieces at an oblique sun.
#extension GL_GOOGLE_include_directive : require
#include "light_space.glsl"
#include "wind.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;

layout(push_constant) uniform Push {
    LightSpaceGpu ls;
    WindGpu wind;
    vec4 material;
    vec4 slabs; // lowest caster height, slabs per metre, slab count K, 0
} pc;

#include "caster_opacity.glsl"

layout(location = 0) in vec2 in_uv;
layout(location = 1) in float in_depth;
layout(location = 2) in float in_height;

#include "komorebi/limits.h"
const int kMaxSlabs = KOMOREBI_MAX_SLABS;
layout(location = 0) out vec4 out_slab[kMaxSlabs];

void main() {
    vec2 du = dFdx(in_uv), dv = dFdy(in_uv);
    if (in_height <= kMinCasterHeight) discard;
    float opacity = caster_opacity(in_uv, du, dv);
    if (opacity <= 0.0) discard;
    int count = int(pc.slabs.z);
    int slab = clamp(int(floor((in_height - pc.slabs.x) * pc.slabs.y)), 0, count - 1);
    for (int k = 0; k < kMaxSlabs; ++k)
        out_slab[k] = k == slab ? vec4(opacity * in_depth, opacity, 0.0, 1.0 - opacity) : vec4(0.0, 0.0, 0.0, 1.0);
}
