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

layout(location = 0) in vec2 in_uv;
layout(location = 1) in float in_depth;
layout(location = 2) in float in_height;

layout(location = 0) out vec4 out_sums;
layout(location = 1) out vec2 out_extremes;

// Casters at or below the receiver plane shadow nothing (t <= 0): the ground itself.
const float kMinCasterHeight = 1e-3;

void main() {
    if (in_height <= kMinCasterHeight) discard;
    float alpha = pc.material.z;
    if (pc.material.w > 0.5) alpha *= texture(base_color, in_uv).a;
    float opacity = 1.0;
    if (pc.material.x == 1.0) {
        if (alpha < pc.material.y) discard;
    } else if (pc.material.x == 2.0) {
        opacity = clamp(alpha, 0.0, 1.0);
        if (opacity <= 0.0) discard;
    }
    out_sums = vec4(opacity * in_depth, opacity, 0.0, 1.0 - opacity);
    out_extremes = vec2(in_depth, -in_depth); // max blend: nearest and farthest from the sun
}
