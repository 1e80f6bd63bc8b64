// Push constants shared by the lighting vertex and fragment stages.
#ifndef KOMOREBI_LIGHTING_GLSL
#define KOMOREBI_LIGHTING_GLSL

#include "light_space.glsl"
#include "wind.glsl"

layout(push_constant) uniform Push {
    mat4 view_proj;     // local space -> clip
    vec4 sun_dir_scale; // L.xyz, sun irradiance factor (0 below the horizon; eclipse dimming)
    vec4 material;      // alpha mode, cutoff, base alpha, has texture
    vec4 base_color;    // linear RGB factor, display mode (0 sRGB, 1 thesis gamma 1/2)
} pc;

#endif
