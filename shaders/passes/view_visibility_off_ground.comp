#version 460
// Per-pixel sun visibility, second pass: the surface pixels off the ground that
// view_visibility.comp listed (trunks, tables, hillsides, leaves). Each finds its surface's
// plane from the depth buffer and its own distance to the casters above it
// (komorebi_cascade_off_ground_visibility), so it never shades itself.
// docs/design.md#receivers-off-the-ground.
#extension GL_GOOGLE_include_directive : require
#include "view_visibility_passes.glsl"

layout(local_size_x = 64) in;

// The surface's normal from the depth buffer: along each axis the neighbour nearer in
// position (so an edge takes the side of the surface the pixel is on). Where both
// neighbours of an axis are sky the surface is taken as facing the sun (no plane offset).
vec3 normal_at(ivec2 pixel, ivec2 size, vec3 p) {
    bool s0, s1;
    vec3 axes[2];
    for (int a = 0; a < 2; ++a) {
        ivec2 step = a == 0 ? ivec2(1, 0) : ivec2(0, 1);
        vec3 forward = position_at(pixel + step, size, s0) - p;
        vec3 back = p - position_at(pixel - step, size, s1);
        if (!s0 && !s1) return vec3(0.0);
        axes[a] = !s1 || (s0 && dot(forward, forward) < dot(back, back)) ? forward : back;
    }
    vec3 n = cross(axes[0], axes[1]);
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}

// V at the pixel of list entry i.
void shade(uint i) {
    uint packed = off_ground_pixels[i];
    ivec2 pixel = ivec2(packed & 0xffffu, packed >> 16);
    ivec2 size = imageSize(mask);
    bool surface;
    vec3 p = position_at(pixel, size, surface);
    vec3 n = normal_at(pixel, size, p);
    // The side the camera sees of a surface facing away from the sun gets no direct light:
    // the surface itself is in the way (a trunk's shaded side, a leaf's underside). Its
    // neighbours in the sun map cannot tell it from the sunlit side a texel away, so it is
    // decided here, by the normal turned toward the camera.
    if (dot(n, view_ray(pixel, size, p)) > 0.0) n = -n;
    float v = pc.levels > 0 && dot(n, komorebi_level[0].ls.L_texel.xyz) < 0.0
                  ? 0.0
                  : komorebi_cascade_off_ground_visibility(p, n, pc.levels, pc.tan_alpha, vec2(pixel));
    imageStore(mask, pixel, vec4(v));
}

void main() {
    uint stride = gl_NumWorkGroups.x * kOffGroundGroup;
    for (uint i = gl_GlobalInvocationID.x; i < off_ground_work[3]; i += stride)
        shade(i);
}
