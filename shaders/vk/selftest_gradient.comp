#version 460
// Writes value = x + width * y + offset into an r32f storage image; the vk self-test
// checks every pixel.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform writeonly image2D target;
layout(push_constant) uniform Push { float offset; } push;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(target, p, vec4(float(p.x + size.x * p.y) + push.offset));
}
