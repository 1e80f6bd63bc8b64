// The per-instance placement every caster-drawing vertex shader applies (vertex binding 1,
// one step per instance; GpuInstance in engine/komorebi/src/casters/gpu_scene.hpp): the rows
// of world = M * local, translation relative to the scene's local origin, and the copy's
// wind phase. A mesh placed once is uploaded in world space with the identity and phase 0,
// which these functions pass through bit for bit.
#ifndef KOMOREBI_CASTER_INSTANCE_GLSL
#define KOMOREBI_CASTER_INSTANCE_GLSL

layout(location = 5) in vec4 in_instance_row0;
layout(location = 6) in vec4 in_instance_row1;
layout(location = 7) in vec4 in_instance_row2;
layout(location = 8) in float in_instance_wind_phase;

vec3 instance_point(vec3 p) {
    vec4 h = vec4(p, 1.0);
    return vec3(dot(in_instance_row0, h), dot(in_instance_row1, h), dot(in_instance_row2, h));
}

// A normal under the placement: the cofactor matrix (det * inverse transpose), right for
// non-uniform scale without an inverse; the fragment shader normalizes.
vec3 instance_normal(vec3 n) {
    vec3 c0 = vec3(in_instance_row0.x, in_instance_row1.x, in_instance_row2.x);
    vec3 c1 = vec3(in_instance_row0.y, in_instance_row1.y, in_instance_row2.y);
    vec3 c2 = vec3(in_instance_row0.z, in_instance_row1.z, in_instance_row2.z);
    vec3 m = n.x * cross(c1, c2) + n.y * cross(c2, c0) + n.z * cross(c0, c1);
    return dot(c0, cross(c1, c2)) < 0.0 ? -m : m;
}

// The instance's wind phase in [0, 1): made on the CPU from where the copy stands in the
// world (kmr::instance_wind_phase), so the trees of a forest do not sway in step.
float instance_wind_phase() {
    return in_instance_wind_phase;
}

#endif
