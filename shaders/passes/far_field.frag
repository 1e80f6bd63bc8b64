#version 460
// The far field's sun map (sun_map.vert's casters along L): only the transmittance T of
// every caster on the ray for a ground receiver, multiplied (1 - opacity per layer). The
// kernels' sums and depths are not needed: far_field_mean.comp averages T into the far field.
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

layout(location = 0) out float out_transmittance;

void main() {
    vec2 du = dFdx(in_uv), dv = dFdy(in_uv);
    if (in_height <= kMinCasterHeight) discard;
    float opacity = caster_opacity(in_uv, du, dv);
    if (opacity <= 0.0) discard;
    out_transmittance = 1.0 - opacity;
}
