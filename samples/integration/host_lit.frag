#version 460
// The host's lit pass: ambient plus the sun, the sun's share multiplied by Komorebi's mask (V
// per pixel, before n.L), read at this very pixel.
layout(location = 0) in vec3 world_normal;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D komorebi_mask;

layout(push_constant) uniform Push {
    mat4 view_proj;
    vec4 sun;
    vec4 albedo;
}
pc;

void main() {
    float v = texelFetch(komorebi_mask, ivec2(gl_FragCoord.xy), 0).r;
    float n_dot_l = max(dot(normalize(world_normal), pc.sun.xyz), 0.0);
    vec3 lit = pc.albedo.rgb * (0.2 + 0.9 * pc.sun.w * v * n_dot_l);
    colour = vec4(pow(lit, vec3(1.0 / 2.2)), 1.0);
}
