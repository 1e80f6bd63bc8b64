#version 460
// Sun irradiance x V x max(0, n.L) plus a sky term, in linear HDR, tonemapped for display.
// V comes per pixel from the module's view_visibility mask (view_visibility.comp), as a
// deferred renderer multiplies its sun light by a shadow mask.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;
layout(set = 0, binding = 1) uniform sampler2D visibility_mask; // V per pixel (nearest)
layout(set = 0, binding = 3) uniform Frame {
    WindGpu wind;
    vec4 sun; // 1: the mask is bound (the sun is up), 0: no sun
} frame;

// The depth pre-pass has already alpha-tested and written the depth: the depth EQUAL test
// runs before this shader, which then shades each pixel once.
layout(early_fragment_tests) in;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec4 out_color;

// A clear day: a warm sun (~5000 K) and a blue sky fill that lights the shade.
const vec3 kSunRadiance = vec3(1.0, 0.9, 0.76) * 3.2;
const vec3 kSky = vec3(0.19, 0.28, 0.5);

vec3 tonemap(vec3 hdr) { return hdr / (1.0 + hdr); }

void main() {
    vec4 albedo = pc.base_color;
    if (pc.material.w > 0.5) albedo.rgb *= texture(base_color, in_uv).rgb;

    vec3 n = normalize(in_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 L = pc.sun_dir_scale.xyz;
    float ndotl = max(dot(n, L), 0.0);
    float v = frame.sun.x > 0.0 ? texelFetch(visibility_mask, ivec2(gl_FragCoord.xy), 0).r : 0.0;
    vec3 hdr = albedo.rgb * (kSunRadiance * pc.sun_dir_scale.w * ndotl * v + kSky * (0.6 + 0.4 * n.y));
    vec3 ldr = tonemap(hdr);
    // The render target is sRGB; the thesis's display curve y = x^(1/2) is applied here
    // and pre-compensated for the sRGB encode.
    if (pc.base_color.w > 0.5) ldr = pow(pow(ldr, vec3(0.5)), vec3(2.2));
    out_color = vec4(ldr, 1.0);
}
