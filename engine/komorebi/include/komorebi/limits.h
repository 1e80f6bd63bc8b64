/* Komorebi's limits, shared by C++ (komorebi/gpu_types.hpp) and GLSL (shaders/common):
   the one place each of these numbers is written. Plain #defines, so both languages read them. */
#ifndef KOMOREBI_LIMITS_H
#define KOMOREBI_LIMITS_H

/* Camera-centred cascade levels a view can have (CascadeOptions::levels). */
#define KOMOREBI_MAX_LEVELS 4
/* Height slabs of the layered method: colour attachments of one raster (DappledSettings::layers). */
#define KOMOREBI_MAX_SLABS 8
/* The widest sun kernel the kernel passes evaluate, in texels of radius: the span tables hold at
   most 65536 texels. Wider kernels coarsen the map instead (LightSpace::kernel_capped). */
#define KOMOREBI_MAX_KERNEL_RADIUS 127
/* Frames a host may have in flight: per-frame buffers and output images are reused this many frames later. */
#define KOMOREBI_FRAMES_IN_FLIGHT 3
/* Seconds after which the wind's motion repeats exactly: every frequency in wind.glsl is a
   whole number of cycles per period, so fp32 time never loses precision. */
#define KOMOREBI_WIND_PERIOD 120.0

#endif
