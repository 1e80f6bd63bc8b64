#version 460
// The far field: the mean over blocks of `reduce` x `reduce` texels of far_field.frag's T, the
// canopy's transmittance along the sun ray for a ground receiver. A coarse map of what
// fraction of the ground the crowns leave lit, read past the last level.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D transmittance; // T, read by texel
layout(set = 0, binding = 1, r32f) uniform writeonly image2D far_field;

layout(push_constant) uniform Push {
    int reduce;
} pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(far_field)))) return;
    ivec2 size = textureSize(transmittance, 0);
    float sum = 0.0;
    int count = 0;
    for (int y = 0; y < pc.reduce; ++y)
        for (int x = 0; x < pc.reduce; ++x) {
            ivec2 q = p * pc.reduce + ivec2(x, y);
            if (any(greaterThanEqual(q, size))) continue;
            sum += texelFetch(transmittance, q, 0).r;
            ++count;
        }
    imageStore(far_field, p, vec4(count > 0 ? sum / float(count) : 1.0));
}
