#version 460
// Writes what the sun-kernel pass needs per texel, summed over every caster on the ray:
// target 0 = (sum opacity * depth, sum opacity, 0, transmittance) with rgb added and alpha
// multiplied (1 - opacity per layer); target 1 = the depths nearest and farthest from the
// sun (max blend of d and -d), used for receivers off the ground.
#extension GL_GOOGLE_include_directive : require
#include "light_space.glsl"
#include "wind.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;

layout(push_constant) uniform Push {
    LightSpaceGpu ls;
    WindGpu wind;
    vec4 material;
} pc;

#include "caster_opacity.glsl"

layout(location = 0) in vec2 in_uv;
layout(location = 1) in float in_depth;
layout(location = 2) in float in_height;

layout(location = 0) out vec4 out_sums;
layout(location = 1) out vec2 out_extremes;

void main() {
    vec2 du = dFdx(in_uv), dv = dFdy(in_uv);
    if (in_height <= kMinCasterHeight) discard;
    float opacity = caster_opacity(in_uv, du, dv);
    if (opacity <= 0.0) discard;
    out_sums = vec4(opacity * in_depth, opacity, 0.0, 1.0 - opacity);
    out_extremes = vec2(in_depth, -in_depth); // max blend: nearest and farthest from the sun
}
