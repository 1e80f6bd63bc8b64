#version 460
// One triangle from push-constant NDC corners, for the executor's graphics test.
layout(push_constant) uniform Push { vec2 corners[3]; } push;

void main() { gl_Position = vec4(push.corners[gl_VertexIndex], 0.0, 1.0); }
