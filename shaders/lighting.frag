#version 460
// Sun irradiance x V x max(0, n.L) plus a sky term, in linear HDR, tonemapped for display.
// Ground receivers read V from the sun-kernel pass; receivers off the ground (trunks, the
// bench) test the casters nearest the sun over a small footprint, since the kernel pass's
// V holds for the ground's distance to the occluders, not theirs.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;
layout(set = 0, binding = 1) uniform sampler2D visibility;  // light-space V, bilinear
layout(set = 0, binding = 2) uniform sampler2D sun_map;     // sums and T (nearest filter)
layout(set = 0, binding = 4) uniform sampler2D sun_nearest; // nearest-caster depth (nearest filter)
layout(set = 0, binding = 3) uniform Frame {
    LightSpaceGpu ls;
    WindGpu wind;
} frame;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec4 out_color;

const vec3 kSunRadiance = vec3(1.0, 0.96, 0.9) * 3.0;
const vec3 kSky = vec3(0.28, 0.36, 0.5);

float off_ground_visibility(vec3 l) {
    vec2 texel = light_to_texel(frame.ls, l.xy);
    float d = l.z - frame.ls.map.z;
    float bias = 2.0 * frame.ls.L_texel.w + 0.02;
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            vec2 uv = (texel + vec2(x, y)) / frame.ls.map.xy;
            float nearest = textureLod(sun_nearest, uv, 0.0).r;
            float t = textureLod(sun_map, uv, 0.0).a;
            sum += nearest > d + bias ? t : 1.0;
        }
    }
    return sum / 9.0;
}

vec3 tonemap(vec3 hdr) { return hdr / (1.0 + hdr); }

void main() {
    vec4 albedo = pc.base_color;
    float alpha = pc.material.z;
    if (pc.material.w > 0.5) {
        vec4 tex = texture(base_color, in_uv);
        albedo.rgb *= tex.rgb;
        alpha *= tex.a;
    }
    if (pc.material.x == 1.0 && alpha < pc.material.y) discard;

    vec3 n = normalize(in_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 L = pc.sun_dir_scale.xyz;
    float v = 0.0;
    if (pc.sun_dir_scale.w > 0.0) {
        vec3 l = to_light(frame.ls, in_position);
        bool ground = in_position.y < 1e-3;
        v = ground ? texture(visibility, light_to_texel(frame.ls, l.xy) / frame.ls.map.xy).r
                   : off_ground_visibility(l);
    }
    float ndotl = max(dot(n, L), 0.0);
    vec3 hdr = albedo.rgb * (kSunRadiance * pc.sun_dir_scale.w * ndotl * v + kSky * (0.6 + 0.4 * n.y));
    vec3 ldr = tonemap(hdr);
    // The render target is sRGB; the thesis's display curve y = x^(1/2) is applied here
    // and pre-compensated for the sRGB encode.
    if (pc.base_color.w > 0.5) ldr = pow(pow(ldr, vec3(0.5)), vec3(2.2));
    out_color = vec4(ldr, 1.0);
}
