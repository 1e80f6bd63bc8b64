#version 460
// Test-only: box sums of the SAT through the engine's own box_sum (common/sun_kernel.glsl),
// one invocation per box, so a test can check thousands of boxes without reading back
// the whole table.
#extension GL_GOOGLE_include_directive : require
#include "light_space.glsl"
// Every kernel push struct starts with ls, tan_alpha, max_radius (kernel_push.h).
struct GatherPush {
    LightSpaceGpu ls;
    float tan_alpha;
    float max_radius;
    int box_count;
    int pad;
};
layout(push_constant) uniform PushBlock { GatherPush pc; };
#include "sun_kernel.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 1, std430) readonly buffer Boxes { ivec4 boxes[]; };  // lo.xy, hi.xy inclusive
layout(set = 0, binding = 2, std430) writeonly buffer Sums { uvec4 sums[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(pc.box_count)) return;
    ivec4 b = boxes[i];
    sums[i] = box_sum(b.xy, b.zw);
}
