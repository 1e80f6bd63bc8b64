#version 460
// Main view: the scene seen by the camera, casters moved by the same wind as in the sun pass.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "caster_instance.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec3 in_pivot;
layout(location = 4) in vec3 in_wind;

layout(set = 0, binding = 3) uniform Frame {
    WindGpu wind;
    vec4 sun;
} frame;

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec2 out_uv;

void main() {
    vec3 p = wind_displace(instance_point(in_position), instance_point(in_pivot), in_wind, frame.wind, instance_wind_phase());
    // The depth pre-pass and the shading draws must rasterize the same depths (depth
    // EQUAL): `precise` forbids the compiler to fuse or reorder this chain differently in
    // the two pipelines (`invariant gl_Position` would say the same, but older
    // validation layers reject the decoration glslang puts on gl_PerVertex).
    precise vec4 clip = pc.view_proj * vec4(p, 1.0);
    gl_Position = clip;
    out_position = p;
    out_normal = instance_normal(in_normal);
    out_uv = in_uv;
}
