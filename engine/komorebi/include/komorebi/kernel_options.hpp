#pragma once
// The parameters of the sun-kernel methods that have any (DappledSettings holds one of
// each). The methods themselves live in engine/komorebi/src/methods/.

#include "komorebi/scene/scene.hpp"

namespace kmr {

/// separable: how it picks its rank.
struct SeparableOptions {
    static constexpr int kMaxRank = 8; ///< two RGBA32F intermediates
    int rank = 0;                      ///< 1..kMaxRank, or 0: the smallest rank within error_budget
    /// Relative Frobenius error of the 64^2 rasterized kernel, for rank 0. 0.15 gives the
    /// disk rank 4: against brute the error stops falling there (separable_test.cpp).
    double error_budget = 0.15;
};

/// layered: where two or more slabs are partial over a receiver's kernel, V is their
/// joint integral over the sun's shape rather than the product of the slabs' V_k.
struct JointOptions {
    bool enabled = true;         ///< false: V = prod V_k everywhere (kernel.layered_combine)
    double error_budget = 0.004; ///< RMS quadrature error wanted at a receiver on an edge
    int samples_per_axis = 0;    ///< n of the n x n grid over the sun's square; 0: from the budget
};

/// layered: the most height slabs (colour attachments of one raster).
constexpr int kMaxSlabs = 8;

/// layered: how the casters are sliced: slab k holds heights [lowest + k / per_metre, + 1 / per_metre).
struct SlabPlan {
    int count = 1;
    float lowest = 0.0f;    ///< metres above the ground
    float per_metre = 0.0f; ///< slabs per metre of height (0: one slab takes everything)
};

/// Uniform slabs over the casters' height range [max(bounds.min.y, 0), bounds.max.y].
/// Throws kmr::InputError for a count outside [1, kMaxSlabs].
SlabPlan plan_slabs(const scene::Bounds& casters, int count);

/// The joint grid's n for `options`: samples_per_axis, or the smallest n whose error on a
/// straight edge across the sun, ~0.5 n^-1.5 for a randomly shifted grid, is within the
/// budget, clamped to [4, 32]. Throws kmr::InputError for a budget <= 0 or a non-zero
/// samples_per_axis outside [2, 64].
int joint_samples_per_axis(const JointOptions& options);

/// pcss (the baseline): tap counts.
struct PcssOptions {
    static constexpr int kMaxTaps = 64;
    int blocker_taps = 16; ///< blocker-search taps, [1, kMaxTaps]
    int pcf_taps = 32;     ///< filtering taps, [1, kMaxTaps]
};

} // namespace kmr
