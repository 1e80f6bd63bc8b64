#version 460
// Evaluates shaders/common/wind.glsl for a list of vertices at a list of wind states, so
// tests check exactly the code the sun pass and the main view run.
#extension GL_GOOGLE_include_directive : require
#include "wind.glsl"

layout(local_size_x = 64) in;

struct Vertex {
    vec4 position; // xyz
    vec4 pivot;    // xyz
    vec4 weights;  // branch weight, flutter weight, phase
};
layout(std430, set = 0, binding = 0) readonly buffer Vertices { Vertex vertices[]; };
layout(std430, set = 0, binding = 1) readonly buffer Winds { WindGpu winds[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Displaced { vec4 displaced[]; };

layout(push_constant) uniform Push {
    uint vertex_count;
    uint wind_count;
} pc;

void main() {
    uint i = gl_GlobalInvocationID.x, k = gl_GlobalInvocationID.y;
    if (i >= pc.vertex_count || k >= pc.wind_count) return;
    Vertex v = vertices[i];
    displaced[k * pc.vertex_count + i] = vec4(wind_displace(v.position.xyz, v.pivot.xyz, v.weights.xyz, winds[k]), 0.0);
}
