#pragma once
// How far the wind moves the casters between two times, from the motions wind.glsl applies
// (their amplitudes and frequencies: shaders/common/wind_model.h). A cascade level computed
// at one wind time is kept while this bound stays within CascadeOptions::cache_motion_texels of its
// texels (CascadeOptions::cache_motion_texels, plan_view). Branch and flutter weights are taken as at most 1, as the
// procedural trees give them (kWindReach assumes the same).

#include "komorebi/gpu_types.hpp"

namespace kmr {

/// Metres any caster vertex lies from its rest position at most in `wind`.
double wind_reach_bound(const WindGpu& wind);
/// Metres per second any caster vertex moves at most in `wind`: each motion's amplitude times
/// its angular frequency, the gust envelope's own rate included.
double wind_speed_bound(const WindGpu& wind);
/// Metres any caster vertex may have moved between `a` and `b`, the same wind at two times:
/// its speed times the time between them (wrapped), and never more than twice its reach.
double wind_motion_bound(const WindGpu& a, const WindGpu& b);

} // namespace kmr
