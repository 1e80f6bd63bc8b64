#version 460
// The host's own vertex shader for both of its passes: world position (metres) and normal in,
// clip position out (the depth pre-pass needs nothing else; the lit pass shades the normal).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 world_normal;

layout(push_constant) uniform Push {
    mat4 view_proj;
    vec4 sun;    // toward the sun (xyz), its irradiance scale (w: 0 below the horizon or eclipsed)
    vec4 albedo; // the mesh's colour
}
pc;

void main() {
    world_normal = normal;
    gl_Position = pc.view_proj * vec4(position, 1.0);
}
