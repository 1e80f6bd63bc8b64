#pragma once
// layered's height slabs and its joint grid, planned from the settings (settings.hpp) and
// the casters' bounds.

#include "komorebi/results.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/settings.hpp"

namespace kmr {

/// Uniform slabs over the casters' height range [max(bounds.min.y, 0), bounds.max.y].
/// Throws kmr::InputError for a count outside [1, kMaxSlabs].
SlabPlan plan_slabs(const scene::Bounds& casters, int count);

/// The joint grid's n for `options`: samples_per_axis, or the smallest n whose error on a
/// straight edge across the sun, ~0.5 n^-1.5 for a randomly shifted grid, is within the
/// budget, clamped to [4, 32]. Throws kmr::InputError for a budget <= 0 or a non-zero
/// samples_per_axis outside [2, 64].
int joint_samples_per_axis(const JointOptions& options);

} // namespace kmr
