#version 460
// The lighting pass's depth pre-pass: only the alpha test, so that the shading draws that
// follow (depth EQUAL, early tests) run the lighting once per pixel instead of once per
// overlapping leaf.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(set = 0, binding = 0) uniform sampler2D base_color;

layout(location = 2) in vec2 in_uv;

void main() {
    if (pc.material.x != 1.0) return; // opaque: nothing to test
    float alpha = pc.material.z;
    if (pc.material.w > 0.5) alpha *= texture(base_color, in_uv).a;
    if (alpha < pc.material.y) discard;
}
