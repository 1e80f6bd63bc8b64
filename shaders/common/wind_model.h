// The wind's amplitudes and frequencies, one definition read by GLSL (wind.glsl moves the
// casters by them) and by C++ (plan/wind_motion.cpp bounds how far the casters move between
// two times, which decides how long a cascade level may be kept). Amplitudes in metres at a
// twig tip (branch weight 1) for strength 1; frequencies in whole cycles per
// KOMOREBI_WIND_PERIOD (komorebi/limits.h), so the motion is continuous across the wrap.
#ifndef KOMOREBI_WIND_MODEL_H
#define KOMOREBI_WIND_MODEL_H

#define KOMOREBI_WIND_LEAN 0.18       // downwind lean at a full gust
#define KOMOREBI_WIND_SWAY_ALONG 0.06 // sway along the wind, 0.4 Hz
#define KOMOREBI_WIND_SWAY_ALONG_CYCLES 48.0
#define KOMOREBI_WIND_SWAY_ACROSS 0.04 // sway across the wind, ~0.31 Hz
#define KOMOREBI_WIND_SWAY_ACROSS_CYCLES 37.0
#define KOMOREBI_WIND_BEND 0.05 // outer branches (weight squared), 1.1 Hz
#define KOMOREBI_WIND_BEND_CYCLES 132.0
#define KOMOREBI_WIND_BEND_RISE 0.4 // the bend's upward part, per unit along the wind
#define KOMOREBI_WIND_FLUTTER 0.012 // a leaf tip's flap (flutter weight 1), 3.5 and 4.6 Hz
#define KOMOREBI_WIND_FLAP_CYCLES 420.0
#define KOMOREBI_WIND_FLAP2_CYCLES 557.0
#define KOMOREBI_WIND_FLAP2 0.5 // the second flap's share
#define KOMOREBI_WIND_TWIST 0.4 // the flap's part across the wind
// The gust envelope: floor + swing (0.5 + 0.5 sin g) (0.6 + 0.4 sin(2 g + 1)), in [0.55, 1].
#define KOMOREBI_WIND_GUST_FLOOR 0.55
#define KOMOREBI_WIND_GUST_SWING 0.45

#endif
