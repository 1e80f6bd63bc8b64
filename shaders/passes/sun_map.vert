#version 460
// Sun pass: casters rendered orthographically along L into the sun map.
#extension GL_GOOGLE_include_directive : require
#include "light_space.glsl"
#include "caster_instance.glsl"
#include "wind.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec3 in_pivot;
layout(location = 4) in vec3 in_wind;

layout(push_constant) uniform Push {
    LightSpaceGpu ls;
    WindGpu wind;
    vec4 material; // alpha mode (0 opaque, 1 mask, 2 blend), cutoff, base alpha, has texture
} pc;

layout(location = 0) out vec2 out_uv;
layout(location = 1) out float out_depth;  // metres along L above d_min
layout(location = 2) out float out_height; // world height above the ground plane

void main() {
    vec3 p = wind_displace(instance_point(in_position), instance_point(in_pivot), in_wind, pc.wind, instance_wind_phase());
    vec3 l = to_light(pc.ls, p);
    vec2 texel = light_to_texel(pc.ls, l.xy);
    gl_Position = vec4(texel / pc.ls.map.xy * 2.0 - 1.0, 0.5, 1.0);
    out_uv = in_uv;
    out_depth = l.z - pc.ls.map.z;
    out_height = p.y;
}
