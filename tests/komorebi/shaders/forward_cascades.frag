#version 460
// A forward shader's use of komorebi_cascades.glsl, compiled with the tests (a build error
// if the include stops working outside view_visibility.comp): the cascades in set 1 from
// binding 0 (the levels buffer, three arrays and the far field) and level 0's height slabs from binding 5, the fragment's position relative to
// the module's local origin from the vertex shader. Its V is view_visibility's, which the
// receiver tests check against Embree (view_visibility also gives V = 0 where the surface
// faces away from the sun, as `cosine` does here).
#extension GL_GOOGLE_include_directive : require
#define KOMOREBI_CASCADE_SET 1
#define KOMOREBI_CASCADE_BINDING 0
#define KOMOREBI_CASCADE_SLAB_BINDING 5
#include "komorebi_cascades.glsl"

layout(location = 0) in vec3 local_position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec4 color;

layout(push_constant) uniform Sun {
    vec4 direction_scale; // L (toward the sun), sun_scale
    vec4 irradiance;      // rgb
    int levels;           // ViewFrame::shader_levels.size()
    float tan_alpha;      // ViewFrame::tan_alpha
} sun;

void main() {
    float v = komorebi_cascade_visibility(local_position, normalize(normal), sun.levels, sun.tan_alpha, gl_FragCoord.xy);
    float cosine = max(dot(normalize(normal), sun.direction_scale.xyz), 0.0);
    color = vec4(sun.irradiance.rgb * sun.direction_scale.w * v * cosine, 1.0);
}
